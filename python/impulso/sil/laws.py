"""Laws for the SIL client. `PdMirror` is the built-in `pd` law written again on this side of
the wire (docs/control.md: quaternion-feedback PD with gyroscopic compensation, the core's
allocation, the remainder modulator), so that a SIL run can be checked against the built-in
one: the same trajectory, to the rounding of two implementations."""

from __future__ import annotations

import math

import numpy as np

from impulso.constants import G0
from impulso.native import core
from impulso.sil.client import Hello, Sensors

# Quaternions are scalar first, [w, x, y, z], Hamilton's product, as on the wire: q_eci_from_b
# turns body axes into ECI (v_eci = q ⊗ v_b ⊗ q*).


def _product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ]
    )


def _conjugate(q: np.ndarray) -> np.ndarray:
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def _dcm(q: np.ndarray) -> np.ndarray:
    """The rotation matrix of a unit quaternion (x_to = M x_from)."""
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _quaternion(m: np.ndarray) -> np.ndarray:
    """The unit quaternion of a rotation matrix (Shepperd's method: the largest of the four
    diagonal combinations is the divisor, so no precision is lost near any angle)."""
    tr = np.trace(m)
    k = int(np.argmax([tr, m[0, 0], m[1, 1], m[2, 2]]))
    if k == 0:
        w = math.sqrt(1.0 + tr) / 2
        q = [
            w,
            (m[2, 1] - m[1, 2]) / (4 * w),
            (m[0, 2] - m[2, 0]) / (4 * w),
            (m[1, 0] - m[0, 1]) / (4 * w),
        ]
    elif k == 1:
        x = math.sqrt(1.0 + 2 * m[0, 0] - tr) / 2
        q = [
            (m[2, 1] - m[1, 2]) / (4 * x),
            x,
            (m[0, 1] + m[1, 0]) / (4 * x),
            (m[0, 2] + m[2, 0]) / (4 * x),
        ]
    elif k == 2:
        y = math.sqrt(1.0 + 2 * m[1, 1] - tr) / 2
        q = [
            (m[0, 2] - m[2, 0]) / (4 * y),
            (m[0, 1] + m[1, 0]) / (4 * y),
            y,
            (m[1, 2] + m[2, 1]) / (4 * y),
        ]
    else:
        z = math.sqrt(1.0 + 2 * m[2, 2] - tr) / 2
        q = [
            (m[1, 0] - m[0, 1]) / (4 * z),
            (m[0, 2] + m[2, 0]) / (4 * z),
            (m[1, 2] + m[2, 1]) / (4 * z),
            z,
        ]
    q = np.array(q)
    return q / np.linalg.norm(q)


def _q_eci_from_lvlh(r: np.ndarray, v: np.ndarray) -> np.ndarray:
    z = -r / np.linalg.norm(r)
    y = -np.cross(r, v)
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    return _quaternion(np.column_stack([x, y, z]))  # columns: LVLH axes in ECI


class PdMirror:
    """Hold a frame (`lvlh` or `eci`, the target at 0/0/0) with the bandwidth form of the PD.

    `inertia_b` and `mass_kg` are the vehicle's at the start (kg·m², kg): the inertia follows
    the mass as the core's does."""

    def __init__(
        self,
        *,
        bandwidth_hz: float,
        damping: float,
        inertia_b,
        mass_kg: float,
        reference: str = "lvlh",
    ):
        self._core = core()
        self.wn, self.zeta = 2 * math.pi * bandwidth_hz, damping
        self.inertia0, self.mass0 = np.asarray(inertia_b, float), float(mass_kg)
        self.reference = reference
        self.allocator = None

    def setup(self, hello: Hello) -> None:
        self.period, self.min_on = hello.period_s, hello.min_on_time_s
        torques, forces, cost = [], [], []
        for t in hello.thrusters:
            f = np.asarray(t["direction_b"]) * t["thrust_N"]
            torques.append(np.cross(t["position_b"], f).tolist())
            forces.append(f.tolist())
            cost.append(t["thrust_N"] / (t["isp_s"] * G0) if t["isp_s"] else t["thrust_N"])
        self.allocator = self._core.Allocator(torques, forces, cost)
        self.remainder = np.zeros(len(hello.thrusters))

    def __call__(self, s: Sensors) -> list[float]:
        q = np.asarray(s.q_eci_from_b, float)
        q = q / np.linalg.norm(q)
        w = np.asarray(s.omega_b)
        r, v = np.asarray(s.r_eci), np.asarray(s.v_eci)
        if self.reference == "lvlh":
            target, w_target_eci = _q_eci_from_lvlh(r, v), np.cross(r, v) / np.dot(r, r)
        else:
            target, w_target_eci = np.array([1.0, 0.0, 0.0, 0.0]), np.zeros(3)
        qw, x, y, z = _product(_conjugate(target), q)  # the body in the target's axes
        theta = 2.0 * (-1.0 if qw < 0 else 1.0) * np.array([x, y, z])
        d_omega = w - _dcm(q).T @ w_target_eci
        inertia = self.inertia0 * (s.mass_kg / self.mass0)
        tau = -(inertia @ (self.wn**2 * theta + 2 * self.zeta * self.wn * d_omega)) + np.cross(
            w, inertia @ w
        )
        duty = np.asarray(self.allocator.solve(tau.tolist()))
        on = np.zeros_like(duty)
        self.remainder += duty * self.period
        fire = (self.remainder >= self.min_on) & (self.remainder > 0)
        on[fire] = np.minimum(self.remainder[fire], self.period)
        self.remainder[fire] -= on[fire]
        return on.tolist()

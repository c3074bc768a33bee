"""Laws for the SIL client. `PdMirror` is the built-in `pd` law written again on this side of
the wire (docs/control.md: quaternion-feedback PD with gyroscopic compensation, the core's
allocation, the remainder modulator), so that a SIL run can be checked against the built-in
one: the same trajectory, to the rounding of two implementations."""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial.transform import Rotation

from impulso.constants import G0
from impulso.sil.client import Hello, Sensors


def _rotation(q_scalar_first) -> Rotation:
    w, x, y, z = q_scalar_first
    return Rotation.from_quat([x, y, z, w])


def _q_eci_from_lvlh(r: np.ndarray, v: np.ndarray) -> Rotation:
    z = -r / np.linalg.norm(r)
    y = -np.cross(r, v)
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    return Rotation.from_matrix(np.column_stack([x, y, z]))  # columns: LVLH axes in ECI


class PdMirror:
    """Hold a frame (`lvlh` or `eci`, the target at 0/0/0) with the bandwidth form of the PD.

    `inertia_b` and `mass_kg` are the vehicle's at the start (kg·m², kg): the inertia follows
    the mass as the core's does."""

    def __init__(self, *, bandwidth_hz: float, damping: float, inertia_b, mass_kg: float, reference: str = "lvlh"):
        from impulso.native import core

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
        q = _rotation(s.q_eci_from_b)
        w = np.asarray(s.omega_b)
        r, v = np.asarray(s.r_eci), np.asarray(s.v_eci)
        if self.reference == "lvlh":
            target, w_target_eci = _q_eci_from_lvlh(r, v), np.cross(r, v) / np.dot(r, r)
        else:
            target, w_target_eci = Rotation.identity(), np.zeros(3)
        x, y, z, qw = (target.inv() * q).as_quat()
        theta = 2.0 * (-1.0 if qw < 0 else 1.0) * np.array([x, y, z])
        d_omega = w - q.inv().apply(w_target_eci)
        inertia = self.inertia0 * (s.mass_kg / self.mass0)
        tau = -(inertia @ (self.wn**2 * theta + 2 * self.zeta * self.wn * d_omega)) + np.cross(w, inertia @ w)
        duty = np.asarray(self.allocator.solve(tau.tolist()))
        on = np.zeros_like(duty)
        self.remainder += duty * self.period
        fire = (self.remainder >= self.min_on) & (self.remainder > 0)
        on[fire] = np.minimum(self.remainder[fire], self.period)
        self.remainder[fire] -= on[fire]
        return on.tolist()

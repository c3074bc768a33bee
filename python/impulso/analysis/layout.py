"""The report of what a thruster layout can do (docs/layouts.md): every figure of one layout,
intact and with each thruster stuck off or on. The geometry and the linear programmes are
`impulso.engine.layout`'s."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from impulso.engine.layout import (
    AXES,
    AXIS_B,
    TOL,
    Layout,
    _duty_bounds,
    _reached,
    _scale,
    cancel_stuck_on,
    inscribed_radius,
    layout_of,
    max_along,
    min_force_per_torque,
    min_propellant_per_torque,
    rank,
    vertices,
    volume,
)
from impulso.results.result import jsonable

# ---------------------------------------------------------------- the report


@dataclass(frozen=True)
class SetFigures:
    """An attainable set (torque in N·m or force in N)."""

    rank: int
    volume: float
    inscribed_radius: float
    max_along: dict[str, float]
    vertices: np.ndarray = field(repr=False)

    @classmethod
    def of(cls, g: np.ndarray) -> SetFigures:
        return cls(
            rank=rank(g),
            volume=volume(g),
            inscribed_radius=inscribed_radius(g),
            max_along={a: max_along(g, AXIS_B[a]) for a in AXES},
            vertices=vertices(g),
        )

    def to_dict(self, unit: str) -> dict:
        return {
            "rank": self.rank,
            f"volume_{unit}3": self.volume,
            f"inscribed_radius_{unit}": self.inscribed_radius,
            f"max_{unit}": dict(self.max_along),
            f"vertices_{unit}": self.vertices.tolist(),
        }


@dataclass(frozen=True)
class StuckOff:
    """Thruster `thruster` never fires."""

    thruster: int
    torque_max: dict[str, float]
    lost_axes: tuple[str, ...]
    controllable: bool
    inscribed_radius: float
    volume: float
    force_per_torque: dict[str, float | None]
    propellant_per_angular_impulse: dict[str, float | None]


@dataclass(frozen=True)
class StuckOn:
    """Thruster `thruster` fires at full thrust for good."""

    thruster: int
    cancellable: bool
    residual_torque_b: np.ndarray
    residual_force_b: np.ndarray
    torque_max: dict[str, float]


@dataclass(frozen=True)
class LayoutReport:
    """Every figure of docs/layouts.md for one layout."""

    name: str
    layout: Layout = field(repr=False)
    torque: SetFigures
    force: SetFigures
    controllable: bool
    axes_controllable: dict[str, bool]
    force_per_torque: dict[str, float | None]
    propellant_per_angular_impulse: dict[str, float | None]
    force_max_torque_free: dict[str, float]
    stuck_off: tuple[StuckOff, ...]
    stuck_on: tuple[StuckOn, ...]

    def to_dict(self) -> dict:
        lay = self.layout
        return jsonable(
            {
                "name": self.name,
                "thrusters": [
                    {
                        "id": i,
                        "position_m": p,
                        "direction": d,
                        "thrust_N": t,
                        "isp_s": None if np.isnan(s) else s,
                        "torque_N_m": tau,
                        "force_N": f,
                    }
                    for i, p, d, t, s, tau, f in zip(
                        lay.ids,
                        lay.position_b,
                        lay.direction_b,
                        lay.thrust,
                        lay.isp,
                        lay.tau_b.T,
                        lay.f_b.T,
                    )
                ],
                "controllable": self.controllable,
                "axes_controllable": self.axes_controllable,
                "torque": self.torque.to_dict("N_m"),
                "force": self.force.to_dict("N"),
                "force_max_torque_free_N": self.force_max_torque_free,
                "force_per_torque_N_per_N_m": self.force_per_torque,
                "propellant_per_angular_impulse_kg_per_N_m_s": self.propellant_per_angular_impulse,
                "stuck_off": [
                    {
                        "thruster": o.thruster,
                        "torque_max_N_m": o.torque_max,
                        "lost_axes": list(o.lost_axes),
                        "controllable": o.controllable,
                        "inscribed_radius_N_m": o.inscribed_radius,
                        "torque_volume_N_m3": o.volume,
                        "force_per_torque_N_per_N_m": o.force_per_torque,
                        "propellant_per_angular_impulse_kg_per_N_m_s": o.propellant_per_angular_impulse,
                    }
                    for o in self.stuck_off
                ],
                "stuck_on": [
                    {
                        "thruster": o.thruster,
                        "cancellable": o.cancellable,
                        "residual_torque_N_m": o.residual_torque_b,
                        "residual_force_N": o.residual_force_b,
                        "torque_max_N_m": o.torque_max,
                    }
                    for o in self.stuck_on
                ],
            }
        )


def _rotation_costs(tau, f, flow, reach: dict[str, float], scale: float) -> tuple[dict, dict]:
    """Force per torque and propellant per angular impulse about each axis the layout reaches."""
    ok = {a: _reached(reach[a], scale) for a in AXES}
    force = {a: min_force_per_torque(tau, f, AXIS_B[a]) if ok[a] else None for a in AXES}
    propellant = {
        a: min_propellant_per_torque(tau, flow, AXIS_B[a]) if ok[a] else None for a in AXES
    }
    return force, propellant


def analyse(layout: Layout, name: str = "") -> LayoutReport:
    tau, f, flow = layout.tau_b, layout.f_b, layout.mass_flow
    scale = _scale(tau)
    torque = SetFigures.of(tau)
    axes = {
        a[1]: _reached(torque.max_along["+" + a[1]], scale)
        and _reached(torque.max_along["-" + a[1]], scale)
        for a in AXES[::2]
    }
    stuck_off = []
    for k, tid in enumerate(layout.ids):
        rest_tau, rest_f, rest_flow = (
            np.delete(tau, k, axis=1),
            np.delete(f, k, axis=1),
            np.delete(flow, k),
        )
        most = {a: max_along(rest_tau, AXIS_B[a]) for a in AXES}
        lost = tuple(
            a for a in AXES if _reached(torque.max_along[a], scale) and not _reached(most[a], scale)
        )
        r = inscribed_radius(rest_tau)
        force, propellant = _rotation_costs(rest_tau, rest_f, rest_flow, most, scale)
        stuck_off.append(
            StuckOff(tid, most, lost, _reached(r, scale), r, volume(rest_tau), force, propellant)
        )
    stuck_on = []
    for k, tid in enumerate(layout.ids):
        least, tau_left, f_left = cancel_stuck_on(tau, f, k)
        # Components below the decision tolerance are the solver's rounding: report them as 0.
        tau_left = np.where(np.abs(tau_left) > TOL * scale, tau_left, 0.0)
        f_left = np.where(np.abs(f_left) > TOL * _scale(f), f_left, 0.0)
        most = {a: max_along(tau, AXIS_B[a], _duty_bounds(layout.n, on=k)) for a in AXES}
        stuck_on.append(StuckOn(tid, not _reached(least, scale), tau_left, f_left, most))
    force, propellant = _rotation_costs(tau, f, flow, torque.max_along, scale)
    return LayoutReport(
        name=name,
        layout=layout,
        torque=torque,
        force=SetFigures.of(f),
        controllable=_reached(torque.inscribed_radius, scale),
        axes_controllable=axes,
        force_per_torque=force,
        propellant_per_angular_impulse=propellant,
        force_max_torque_free={a: max_along(f, AXIS_B[a], free_of=tau) for a in AXES},
        stuck_off=tuple(stuck_off),
        stuck_on=tuple(stuck_on),
    )


def analyse_scenario(scenario, real: bool = False) -> LayoutReport:
    return analyse(layout_of(scenario, real), scenario.name + (" (real thrusters)" if real else ""))

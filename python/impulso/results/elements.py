"""A row's state and osculating elements: the one place a run's output turns a state into
elements (`Result.state`/`Result.elements`, a campaign sample's figures)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from impulso.constants import MU_EARTH
from impulso.native import core


def row_state(columns: Mapping[str, Any], k: int = -1) -> tuple[list[float], list[float]]:
    """Row k's position (m) and velocity (m/s), ECI: the last row by default."""
    c = columns
    return (
        [float(c["x_m"][k]), float(c["y_m"][k]), float(c["z_m"][k])],
        [float(c["vx_m_s"][k]), float(c["vy_m_s"][k]), float(c["vz_m_s"][k])],
    )


def row_elements(columns: Mapping[str, Any], k: int = -1, mu: float = MU_EARTH) -> dict:
    """Row k's osculating elements about a body of gravitational parameter `mu` (the core's
    `state_to_elements`: a, e, i, raan, argp, nu in radians, apoapsis, periapsis, period, ...)."""
    return core().state_to_elements(mu, *row_state(columns, k))

"""The unit of a time-series column, read from its name's suffix (docs/scenario.md, "Results").

Column names carry their unit (`x_m`, `vx_m_s`, `wx_rad_s`, `torque_cmd_x_N_m`); the SI base
quantities without a suffix are dimensionless (`e`, the quaternion). This is what
`Result.to_xarray` puts in each variable's `units` attribute (UDUNITS spellings, which pint and
astropy both read).
"""

from __future__ import annotations

# Longest first: `_m_s` before `_s` and `_m`, `_N_m` before `_m`, `_deg_s` before `_s`.
SUFFIXES = (
    ("_rad_s", "rad/s"),
    ("_deg_s", "deg/s"),
    ("_m_s", "m/s"),
    ("_N_m", "N m"),
    ("_J_kg", "J/kg"),
    ("_kg", "kg"),
    ("_deg", "deg"),
    ("_rad", "rad"),
    ("_N", "N"),
    ("_m", "m"),
    ("_s", "s"),
)
DIMENSIONLESS = frozenset({"qw", "qx", "qy", "qz", "e"})
DESCRIPTIONS = {
    "thrusters_on": "bit k-1 set while thruster k fires",
    "mode": "control mode: 0 detumble, 1 hold, 2 slew, 3 point, 4 burn (docs/control.md)",
}


def unit_of(column: str) -> str | None:
    """The unit of `column` ("1" when dimensionless), or None when the name carries none."""
    if column in DIMENSIONLESS:
        return "1"
    for suffix, unit in SUFFIXES:
        if column.endswith(suffix) and len(column) > len(suffix):
            return unit
    return None


def column_attrs(column: str) -> dict[str, str]:
    """xarray attributes of a column: `units` when known, `description` for the coded ones."""
    attrs = {}
    unit = unit_of(column)
    if unit is not None:
        attrs["units"] = unit
    if column in DESCRIPTIONS:
        attrs["description"] = DESCRIPTIONS[column]
    return attrs

"""astropy inputs to a scenario: `Quantity` values and `Time` epochs, made plain before validation.

A field's unit is in its name (`mass_kg`, `duration_s`, `altitude_km`, `thrust_N`,
`max_rate_deg_s`, ...; docs/conventions.md), so a `Quantity` given for it is converted to that
unit; a quantity of the wrong dimension, or given for a field whose name carries no unit, is an
error naming the field. An `astropy.time.Time` for a date field (`orbit.epoch`) becomes the UTC
`datetime` the model takes. Plain numbers pass untouched, and when astropy was never imported
nothing is looked at: a value cannot be a Quantity then (the check costs one dict lookup).
"""

from __future__ import annotations

import sys
from datetime import timezone
from typing import Any

from impulso.scenario.issues import Rule

# Field-name suffix -> astropy unit string, longest first (`_rad_s` before `_s`).
SUFFIX_UNITS = (
    ("_N_m_s_per_rad", "N m s / rad"),
    ("_N_m_per_rad", "N m / rad"),
    ("_A_m2", "A m2"),
    ("_kgm2", "kg m2"),
    ("_rad_s", "rad / s"),
    ("_deg_s", "deg / s"),
    ("_m_s", "m / s"),
    ("_m2", "m2"),
    ("_km", "km"),
    ("_kg", "kg"),
    ("_deg", "deg"),
    ("_hz", "Hz"),
    ("_pct", "percent"),
    ("_N", "N"),
    ("_m", "m"),
    ("_s", "s"),
)
DATE_FIELDS = frozenset({"epoch"})


def field_unit(name: str) -> str | None:
    """The unit a field's name implies, or None."""
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix) and len(name) > len(suffix):
            return unit
    return None


def plain_inputs(data: Any) -> Any:
    """`data` (a model's raw input mapping) with its astropy values made plain numbers and
    datetimes; any other input is returned as it is."""
    if "astropy" not in sys.modules or not isinstance(data, dict):
        return data
    from astropy.time import Time
    from astropy.units import Quantity

    out = None
    for key, value in data.items():
        if isinstance(value, Time) and key in DATE_FIELDS:
            new = _datetime(value, key)
        elif isinstance(value, Quantity):
            new = _number(value, key)
        elif isinstance(value, (list, tuple)) and any(isinstance(v, Quantity) for v in value):
            new = [_number(v, key, k) if isinstance(v, Quantity) else v for k, v in enumerate(value)]
        else:
            continue
        if out is None:
            out = dict(data)
        out[key] = new
    return data if out is None else out


def _number(q, key: str, index: int | None = None):
    from astropy.units import UnitConversionError, UnitsError

    where = (key,) if index is None else (key, index)
    unit = field_unit(key)
    try:
        value = q.to_value(unit if unit is not None else "")
    except (UnitConversionError, UnitsError):
        if unit is None:
            raise Rule(f"takes a plain number, not a quantity in {q.unit}", *where) from None
        raise Rule(f"must be in {unit} or a unit of the same dimension (got {q.unit})", *where) from None
    return value.tolist() if getattr(value, "ndim", 0) else float(value)


def _datetime(t, key: str):
    if not t.isscalar:
        raise Rule("must be one time, not an array of them", key)
    # to_datetime refuses leap seconds (23:59:60): say so rather than show astropy's words.
    try:
        return t.utc.to_datetime(timezone=timezone.utc)
    except ValueError as e:
        raise Rule(f"cannot be a Python datetime ({e})", key) from None

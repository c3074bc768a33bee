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

from impulso.errors import FieldIssue, ScenarioError
from impulso.scenario.issues import format_path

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
    """`data` (a scenario's raw input, nested mappings and lists) with its astropy values made
    plain numbers and datetimes, each by the name of the field that holds it; any other input is
    returned as it is. A value that cannot be converted is a `ScenarioError` at its path."""
    if "astropy" not in sys.modules or not isinstance(data, dict):
        return data
    from astropy.time import Time
    from astropy.units import Quantity

    def walk(path: tuple, value: Any) -> Any:
        key = next((p for p in reversed(path) if isinstance(p, str)), "")
        if isinstance(value, Time) and key in DATE_FIELDS:
            return _datetime(value, path)
        if isinstance(value, Quantity):
            return _number(value, key, path)
        if isinstance(value, dict):
            return {k: walk((*path, k), v) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [walk((*path, k), v) for k, v in enumerate(value)]
        return value

    return walk((), data)


def _bad(path: tuple, reason: str) -> ScenarioError:
    return ScenarioError(FieldIssue(format_path(path), reason, "bad_quantity", {}))


def _number(q, key: str, path: tuple):
    from astropy.units import UnitConversionError, UnitsError

    unit = field_unit(key)
    try:
        value = q.to_value(unit if unit is not None else "")
    except (UnitConversionError, UnitsError):
        if unit is None:
            raise _bad(path, f"takes a plain number, not a quantity in {q.unit}") from None
        raise _bad(
            path, f"must be in {unit} or a unit of the same dimension (got {q.unit})"
        ) from None
    return value.tolist() if getattr(value, "ndim", 0) else float(value)


def _datetime(t, path: tuple):
    if not t.isscalar:
        raise _bad(path, "must be one time, not an array of them")
    # to_datetime refuses leap seconds (23:59:60): say so rather than show astropy's words.
    try:
        return t.utc.to_datetime(timezone=timezone.utc)
    except ValueError as e:
        raise _bad(path, f"cannot be a Python datetime ({e})") from None

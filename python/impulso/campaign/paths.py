"""Typed field paths into a scenario: `spacecraft.mass_kg`, `thrusters.custom[3].thrust_N`,
`firings[*].start_s`, `attitude.rate_rad_s[1]`, `control.modes[1].yaw_deg` (docs/campaigns.md).

A path is parsed once and resolved against the base scenario: every name must be a field of the
model it is read from, every index must exist, `[*]` stands for every item of a list. Resolving
gives the concrete paths (one per number the campaign sets), each written as a column name. The
thruster paths `thrusters.thrust_N` and `thrusters.misalignment_deg` are not fields but the real
hardware's tolerances; `thrusters.py` resolves them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from pydantic import BaseModel

from impulso.campaign.errors import DispersionError

Part = str | int  # a field name or a list index; "*" (every item) only before resolving

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_INDEX = re.compile(r"\[(\*|[0-9]+)\]")


def parse(text: str, where: str) -> tuple[Part, ...]:
    """`a.b[2].c[*]` -> ('a', 'b', 2, 'c', '*'); `where` names the entry in errors."""
    if not isinstance(text, str) or not text:
        raise DispersionError(
            where, "a path must be a non-empty string such as spacecraft.mass_kg", "path_not_text"
        )
    parts: list[Part] = []
    pos = 0
    while pos < len(text):
        if parts and text[pos] == ".":
            pos += 1
        m = _NAME.match(text, pos)
        if not m:
            raise DispersionError(
                where,
                f"cannot read the path at character {pos + 1} ({text[pos:]!r}): expected a field name",
                "path_unreadable",
                {"at": pos + 1, "rest": text[pos:]},
            )
        parts.append(m.group(0))
        pos = m.end()
        while (m := _INDEX.match(text, pos)) is not None:
            parts.append("*" if m.group(1) == "*" else int(m.group(1)))
            pos = m.end()
        if pos < len(text) and text[pos] != ".":
            raise DispersionError(
                where,
                f"cannot read the path at character {pos + 1} ({text[pos:]!r})",
                "path_unreadable",
                {"at": pos + 1, "rest": text[pos:]},
            )
    return tuple(parts)


def render(parts: tuple[Part, ...]) -> str:
    """('firings', 0, 'start_s') -> 'firings[0].start_s'."""
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) or p == "*" else (f".{p}" if out else p)
    return out


@dataclass(frozen=True)
class Leaf:
    """A concrete path and the base scenario's value there."""

    parts: tuple[Part, ...]
    value: Any

    @property
    def name(self) -> str:
        return render(self.parts)


def resolve(
    scenario: BaseModel, parts: tuple[Part, ...], where: str, *, numbers: bool
) -> list[Leaf]:
    """The concrete leaves a path names in `scenario`. With `numbers`, each leaf is a float
    field (a list of floats expands to its components); otherwise any field is a leaf."""
    leaves: list[Leaf] = []
    _walk(scenario, parts, (), where, numbers, leaves)
    return leaves


def _walk(
    obj: Any,
    rest: tuple[Part, ...],
    done: tuple[Part, ...],
    where: str,
    numbers: bool,
    out: list[Leaf],
) -> None:
    if not rest:
        _leaf(obj, done, where, numbers, out)
        return
    head, tail = rest[0], rest[1:]
    here = render(done) or "the scenario"
    if isinstance(head, str) and head != "*":
        if not isinstance(obj, BaseModel):
            raise DispersionError(
                where,
                f"{here} has no field {head!r} (it is {_kind(obj)})",
                "path_no_field",
                {"path": render(done), "field": head, "fields": []},
            )
        fields = type(obj).model_fields
        if head not in fields:
            raise DispersionError(
                where,
                f"{here} has no field {head!r} (its fields: {', '.join(fields)})",
                "path_no_field",
                {"path": render(done), "field": head, "fields": list(fields)},
            )
        value = getattr(obj, head)
        if value is None and tail:
            raise DispersionError(
                where,
                f"{render(done + (head,))} is not set in the base scenario: give it there to vary what is below it",
                "path_not_set",
                {"path": render(done + (head,))},
            )
        _walk(value, tail, done + (head,), where, numbers, out)
        return
    if not isinstance(obj, list):
        raise DispersionError(
            where,
            f"{here} is {_kind(obj)}, not a list: it takes no index",
            "path_not_a_list",
            {"path": render(done)},
        )
    if head == "*":
        if not obj:
            raise DispersionError(
                where,
                f"{here} is empty in the base scenario: [*] names nothing",
                "path_empty_list",
                {"path": render(done)},
            )
        for k, item in enumerate(obj):
            _walk(item, tail, done + (k,), where, numbers, out)
        return
    if head >= len(obj):
        raise DispersionError(
            where,
            f"{here} has {len(obj)} item(s) in the base scenario: index {head} does not exist",
            "path_no_index",
            {"path": render(done), "count": len(obj), "index": head},
        )
    _walk(obj[head], tail, done + (head,), where, numbers, out)


def _leaf(obj: Any, done: tuple[Part, ...], where: str, numbers: bool, out: list[Leaf]) -> None:
    if not numbers:
        if isinstance(obj, BaseModel):
            raise DispersionError(
                where,
                f"{render(done)} is a section, not a value: name one of its fields",
                "path_section",
                {"path": render(done)},
            )
        out.append(Leaf(done, obj.model_dump(mode="json") if isinstance(obj, BaseModel) else obj))
        return
    if isinstance(obj, list) and obj and all(_is_float(x) for x in obj):
        out.extend(Leaf(done + (k,), float(x)) for k, x in enumerate(obj))
        return
    if _is_float(obj):
        out.append(Leaf(done, float(obj)))
        return
    name = render(done)
    if obj is None:
        raise DispersionError(
            where,
            f"{name} is not set (null) in the base scenario: give it a value there to vary it",
            "path_null",
            {"path": name},
        )
    if isinstance(obj, int) and not isinstance(obj, bool):
        raise DispersionError(
            where,
            f"{name} is an integer field: sweep its values with grid:, not a distribution",
            "path_integer",
            {"path": name},
        )
    if isinstance(obj, list):
        raise DispersionError(
            where,
            f"{name} is not a list of numbers: name one of its items ({name}[0]...)",
            "path_not_numbers",
            {"path": name},
        )
    raise DispersionError(
        where,
        f"{name} is {_kind(obj)}, not a number: a distribution needs a number (grid: takes any value)",
        "path_not_a_number",
        {"path": name},
    )


def _is_float(x: Any) -> bool:
    return isinstance(x, float)


def _kind(obj: Any) -> str:
    if isinstance(obj, BaseModel):
        return "a section"
    if isinstance(obj, list):
        return "a list"
    if isinstance(obj, bool):
        return "true/false"
    if isinstance(obj, (int, float)):
        return "a number"
    if obj is None:
        return "null"
    return f"a {type(obj).__name__}"


def set_in(data: Any, parts: tuple[Part, ...], value: Any) -> Any:
    """`data` (plain dicts and lists) with `value` at `parts`; the containers along the path are
    copied, the rest shared, so a sample costs its paths, not a deep copy of the scenario."""
    if not parts:
        return value
    head, tail = parts[0], parts[1:]
    copy = dict(data) if isinstance(data, dict) else list(data)
    copy[head] = set_in(data[head], tail, value)
    return copy


def get_in(data: Any, parts: tuple[Part, ...]) -> Any:
    for p in parts:
        data = data[p]
    return data

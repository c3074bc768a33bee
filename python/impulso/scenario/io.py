"""Reading and writing scenarios: YAML or JSON text, files, canonical hashing.

Every failure becomes a `ScenarioError` naming what is wrong and where (a YAML syntax error
names the line; a duplicated key names the key), never a traceback.

Text (YAML, JSON) is validated as the HTTP API validates a JSON body: pydantic's strict JSON
mode, where `'20'` is not 20 and `true` is not 1 (a YAML timestamp is its ISO text; `1e5` is a
number, as in JSON and YAML 1.2). Python data (`Scenario.from_dict`) keeps pydantic's lax mode,
which takes numpy numbers and astropy quantities.
"""

from __future__ import annotations

import hashlib
import json
import re
import sys
from datetime import date, datetime
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from impulso.errors import FieldIssue, ScenarioError
from impulso.scenario.issues import format_path, issues_from_pydantic
from impulso.scenario.limits import MAX_SCENARIO_BYTES
from impulso.scenario.models import Scenario


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses a key given twice (PyYAML silently keeps the last one)."""


# libyaml's parser, where PyYAML was built with it: the same safe constructor (ours, in Python)
# and resolver on a C scanner and parser, about 8 times faster on a preset.
_FastLoader = (
    type(
        "_UniqueKeyCLoader",
        (yaml.CSafeLoader,),
        {"__doc__": "_UniqueKeyLoader on libyaml's parser."},
    )
    if hasattr(yaml, "CSafeLoader")
    else _UniqueKeyLoader
)


def _construct_mapping(loader, node: yaml.MappingNode, deep: bool = False) -> dict:
    loader.flatten_mapping(node)
    out: dict = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in out:
            raise yaml.constructor.ConstructorError(
                None, None, f"key {key!r} is given twice", key_node.start_mark
            )
        out[key] = loader.construct_object(value_node, deep=deep)
    return out


class LongInteger(str):
    """The digits of an integer longer than `int()` converts (sys.get_int_max_str_digits)."""


def _integer(text: str) -> int | LongInteger:
    try:
        return int(text)
    except ValueError:  # over the digit limit: no bound of the scenario is that far
        return LongInteger(text)


def _construct_int(loader, node: yaml.ScalarNode):
    try:
        return loader.construct_yaml_int(node)
    except ValueError:
        return LongInteger(node.value)


# YAML 1.1 reads 1e5 and 1.0e5 as strings (its floats need a dot and a signed exponent); JSON
# and YAML 1.2 read numbers, and so does a scenario.
_EXPONENT_FLOAT = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$")

for _loader in {_UniqueKeyLoader, _FastLoader}:
    _loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
    _loader.add_constructor("tag:yaml.org,2002:int", _construct_int)
    _loader.add_implicit_resolver("tag:yaml.org,2002:float", _EXPONENT_FLOAT, list("-+0123456789."))


def load_yaml(text: str, source: str = "scenario") -> Any:
    try:
        return yaml.load(text, Loader=_FastLoader)
    except yaml.YAMLError as fast_error:
        error = fast_error
    # The message comes from the pure-Python parser, whose wording and marks users (and tests)
    # know; libyaml words some errors differently. Only bad input pays for the second parse.
    if _FastLoader is not _UniqueKeyLoader:
        try:
            yaml.load(text, Loader=_UniqueKeyLoader)
        except yaml.YAMLError as e:
            error = e
    mark = getattr(error, "problem_mark", None) or getattr(error, "context_mark", None)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
    problem = getattr(error, "problem", None) or str(error)
    raise ScenarioError(
        FieldIssue("", f"{source}: not valid YAML{where}: {problem}", "not_yaml", {})
    ) from None


def scenario_from_data(data: Any, base_dir: Path | None = None):
    """`base_dir`: where relative file paths in the scenario (`environment.eop`) are taken from."""
    if isinstance(data, Scenario):
        return data
    if data is None:
        raise ScenarioError(FieldIssue("", "the scenario is empty", "empty_file", {}))
    if not isinstance(data, dict):
        raise ScenarioError(
            FieldIssue(
                "",
                "a scenario must be a mapping of fields (name, duration_s, ...)",
                "not_a_mapping",
                {},
            )
        )
    try:
        return Scenario.model_validate(data, context={"base_dir": base_dir})
    except ValidationError as e:
        raise ScenarioError(issues_from_pydantic(e)) from None


def scenario_from_text(text: str, source: str = "scenario", base_dir: Path | None = None):
    return scenario_from_json_data(load_yaml(text, source), base_dir)  # JSON is YAML


def _unreadable(data: Any) -> FieldIssue | None:
    """The first value JSON has no word for (an integer too long to read, a YAML !!binary or
    !!set), or None."""
    stack: list[tuple[tuple, Any]] = [((), data)]
    while stack:
        path, value = stack.pop()
        if isinstance(value, dict):
            stack.extend((path + (str(k),), v) for k, v in reversed(list(value.items())))
        elif isinstance(value, list):
            stack.extend((path + (i,), v) for i, v in reversed(list(enumerate(value))))
        elif isinstance(value, LongInteger):
            digits, most = len(value.lstrip("-+")), sys.get_int_max_str_digits()
            return FieldIssue(
                format_path(path),
                f"an integer of {digits} digits is beyond every bound (a number here "
                f"has at most {most} digits)",
                "integer_too_long",
                {"digits": digits, "max_digits": most},
            )
        elif not (value is None or isinstance(value, (str, bool, int, float, datetime, date))):
            return FieldIssue(
                format_path(path),
                f"a {type(value).__name__} is not scenario data (numbers, text, lists, mappings)",
                "not_scenario_data",
                {"type": type(value).__name__},
            )
    return None


def _json_value(value: Any) -> str:
    if isinstance(value, datetime):
        return value.isoformat()
    if isinstance(value, date):  # a YAML date: its midnight, UTC as any epoch without an offset
        return datetime(value.year, value.month, value.day).isoformat()
    raise TypeError(type(value).__name__)  # _unreadable found none: unreachable


def scenario_from_json_data(data: Any, base_dir: Path | None = None):
    """A scenario from parsed text (YAML or JSON), validated as the HTTP API validates a JSON
    body (pydantic's strict JSON mode): no number from a string, no boolean for a number."""
    if data is None:
        raise ScenarioError(FieldIssue("", "the scenario is empty", "empty_file", {}))
    if not isinstance(data, dict):
        raise ScenarioError(
            FieldIssue(
                "",
                "a scenario must be a mapping of fields (name, duration_s, ...)",
                "not_a_mapping",
                {},
            )
        )
    problem = _unreadable(data)
    if problem is not None:
        raise ScenarioError(problem)
    text = json.dumps(
        data, default=_json_value
    )  # NaN and infinities as JSON5 words: refused at their field
    try:
        return Scenario.model_validate_json(text, strict=True, context={"base_dir": base_dir})
    except ValidationError as e:
        raise ScenarioError(issues_from_pydantic(e)) from None


def _decoded(data: bytes, where: str, kind: str, field: str, limit: int) -> str:
    if len(data) > limit:
        raise ScenarioError(
            FieldIssue(
                field,
                f"{where}: is larger than {limit:,} bytes, more than any {kind} file",
                "file_too_large",
                {"limit_bytes": limit},
            )
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ScenarioError(
            FieldIssue(
                field,
                f"{where}: is not UTF-8 text (byte {e.start} is {data[e.start]:#04x})",
                "not_utf8",
                {"byte": e.start},
            )
        ) from None


def read_text(
    p: Path, kind: str = "scenario", field: str = "", limit: int = MAX_SCENARIO_BYTES
) -> str:
    """A UTF-8 file's text, read to at most `limit` bytes (a device such as /dev/zero, or a huge
    file, stops there); a missing, unreadable, oversized or non-UTF-8 file is a `ScenarioError`
    at `field`."""
    try:
        with open(p, "rb") as f:
            data = f.read(limit + 1)
    except FileNotFoundError:
        raise ScenarioError(FieldIssue(field, f"{p}: no such file", "no_such_file", {})) from None
    except IsADirectoryError:
        raise ScenarioError(
            FieldIssue(field, f"{p}: is a directory, not a {kind} file", "is_a_directory", {})
        ) from None
    except OSError as e:
        raise ScenarioError(
            FieldIssue(field, f"{p}: cannot be read ({e.strerror or e})", "file_unreadable", {})
        ) from None
    return _decoded(data, str(p), kind, field, limit)


def read_stream(
    stream, where: str = "<stdin>", kind: str = "scenario", limit: int = MAX_SCENARIO_BYTES
) -> str:
    """A binary stream's UTF-8 text, to at most `limit` bytes, as `read_text` reads a file."""
    try:
        data = stream.read(limit + 1)
    except OSError as e:
        raise ScenarioError(
            FieldIssue("", f"{where}: cannot be read ({e.strerror or e})", "file_unreadable", {})
        ) from None
    return _decoded(data, where, kind, "", limit)


def scenario_from_file(path: Any):
    p = Path(path)
    text = read_text(p)
    if p.suffix.lower() == ".json":
        try:
            data = json.loads(text, parse_int=_integer)
        except json.JSONDecodeError as e:
            raise ScenarioError(
                FieldIssue(
                    "",
                    f"{p}: not valid JSON at line {e.lineno}, column {e.colno}: {e.msg}",
                    "not_json",
                    {},
                )
            ) from None
        except RecursionError:
            raise ScenarioError(
                FieldIssue("", f"{p}: nested too deeply", "nested_too_deeply", {})
            ) from None
        return scenario_from_json_data(data, p.parent)
    return scenario_from_text(text, source=str(p), base_dir=p.parent)


class _Dumper(yaml.SafeDumper):
    """Mappings as blocks, lists of numbers on one line, firings one per line."""


def _represent_list(dumper: yaml.SafeDumper, data: list):
    flow = all(not isinstance(x, (list, dict)) for x in data) or all(
        isinstance(x, list) for x in data
    )
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)


def _represent_dict(dumper: yaml.SafeDumper, data: dict):
    # Short mappings of scalars inside a list (firings, custom thrusters) read best on one line.
    return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=False)


_Dumper.add_representer(list, _represent_list)
_Dumper.add_representer(dict, _represent_dict)


def scenario_to_yaml(scenario) -> str:
    """YAML a user can read and edit: model order, no nulls (absent means default)."""
    data = scenario.model_dump(mode="json", exclude_none=True)
    for key in ("firings",):
        data[key] = [_FlowDict(d) for d in data.get(key, [])]
    if "custom" in data.get("thrusters", {}):
        data["thrusters"]["custom"] = [_FlowDict(d) for d in data["thrusters"]["custom"]]
    if "tle" in data.get("orbit", {}):
        # One quoted line each, as the TLE prints: a flow list would fold it at the width.
        data["orbit"]["tle"] = _LineList(data["orbit"]["tle"])
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, width=110, allow_unicode=True)


class _FlowDict(dict):
    pass


class _LineList(list):
    pass


_Dumper.add_representer(
    _LineList,
    lambda d, data: yaml.SequenceNode(
        "tag:yaml.org,2002:seq",
        [yaml.ScalarNode("tag:yaml.org,2002:str", x, style="'") for x in data],
        flow_style=False,
    ),
)


_Dumper.add_representer(
    _FlowDict,
    lambda d, data: d.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=True),
)


def canonical_json(data: Any) -> str:
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False)


def scenario_hash(scenario) -> str:
    return hashlib.sha256(canonical_json(scenario.to_dict()).encode()).hexdigest()

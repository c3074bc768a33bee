"""Every preset and example scenario compiles to a problem that schema/problem.schema.json (the
core's own schema of its input, generated from crates/impulso-core/src/spec/) accepts."""

import json
from pathlib import Path

import jsonschema
import pytest

from impulso import Scenario, presets

ROOT = Path(__file__).parents[2]
SCHEMA = json.loads((ROOT / "schema" / "problem.schema.json").read_text())
CASES = [f"preset:{n}" for n in presets.names()] + [
    f"example:{p.name}" for p in sorted((ROOT / "examples").glob("*.yaml"))
]


def _scenario(case: str) -> Scenario:
    kind, name = case.split(":", 1)
    return presets.get(name) if kind == "preset" else Scenario.from_file(ROOT / "examples" / name)


@pytest.mark.parametrize("case", CASES)
def test_the_compiled_problem_meets_the_cores_schema(case):
    problem = json.loads(json.dumps(_scenario(case).compile()))  # what simulate sends the core
    jsonschema.Draft202012Validator(SCHEMA).validate(problem)


def test_the_schema_rejects_what_the_core_rejects():
    problem = json.loads(json.dumps(presets.get("thesis").compile()))
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.Draft202012Validator(SCHEMA).validate({**problem, "not_a_field": 1})

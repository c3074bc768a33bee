"""schema/scenario.schema.json is generated from the models and committed: it must be current."""

from __future__ import annotations

import json
from pathlib import Path

from impulso.scenario.schema_export import FILENAME, main, render

SCHEMA = Path(__file__).parents[2] / "schema" / FILENAME


def test_schema_in_sync():
    assert SCHEMA.read_text(encoding="utf-8") == render(), "run `make schema`"


def test_schema_says_it_is_generated():
    data = json.loads(SCHEMA.read_text())
    assert "Generated" in data["$comment"] and data["additionalProperties"] is False


def test_check_mode_fails_on_a_stale_file(tmp_path, capsys):
    (tmp_path / FILENAME).write_text("{}\n")
    assert main(["--check", str(tmp_path)]) == 1
    assert "make schema" in capsys.readouterr().err
    assert main([str(tmp_path)]) == 0
    assert main(["--check", str(tmp_path)]) == 0

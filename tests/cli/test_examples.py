"""Every example runs: scenario files through `impulso run`, scripts as a user would run them."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).parents[2] / "examples"
SCENARIOS = sorted(EXAMPLES.glob("*.yaml"))
SCRIPTS = sorted(EXAMPLES.glob("*.py"))


def test_there_are_examples():
    assert SCENARIOS and SCRIPTS


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.name)
def test_scenario_example_runs(cli, path, tmp_path):
    r = cli("run", path, "--out", tmp_path)
    assert r.exit_code == 0, r.output
    assert (tmp_path / "summary.json").is_file() and (tmp_path / "report.png").is_file()


@pytest.mark.parametrize("path", SCRIPTS, ids=lambda p: p.name)
def test_script_example_runs(path, tmp_path):
    out = subprocess.run(
        [sys.executable, str(path), str(tmp_path)], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr[-2000:]
    assert any(tmp_path.iterdir())

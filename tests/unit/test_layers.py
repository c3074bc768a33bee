"""The import contracts of .importlinter hold (scenario is a leaf, only campaign uses dask, ...)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parents[2]


def test_import_contracts():
    exe = Path(sys.executable).with_name("lint-imports")
    out = subprocess.run(
        [str(exe), "--config", str(ROOT / ".importlinter")],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout[-3000:]


def test_scenario_imports_without_heavy_dependencies():
    code = "import sys, impulso.scenario; print(any(m in sys.modules for m in ('matplotlib', 'dask', 'fastapi')))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


# The engine's checks are installed into the scenario model by `import impulso` (which runs
# before any submodule): a user who imports the scenario submodule first still gets them.
_ENGINE_CHECKED = """
from impulso.scenario import Scenario
from impulso.errors import ScenarioError
for data in (
    {"thrusters": {"layout": "cube8", "thrust_N": 1000.0},
     "firings": [{"thruster": 1, "start_s": 0.0, "end_s": 1.0}]},
    {"thrusters": {"custom": [
        {"id": 1, "position_m": [0.0, 0.05, 0.0], "direction": [1, 0, 0], "thrust_N": 0.01},
        {"id": 2, "position_m": [0.0, -0.05, 0.0], "direction": [1, 0, 0], "thrust_N": 0.01}]},
     "control": {"rate_hz": 10.0, "modes": [{"at_s": 0.0, "mode": "detumble"}]}},
):
    try:
        Scenario.from_dict(data)
    except ScenarioError as e:
        print(*[i.code for i in e.issues])
"""


def test_the_scenario_submodule_alone_gets_the_engine_checks():
    out = subprocess.run(
        [sys.executable, "-c", _ENGINE_CHECKED], capture_output=True, text=True, check=True
    )
    assert out.stdout.split() == ["thrust_accel", "not_controllable"], out.stdout + out.stderr

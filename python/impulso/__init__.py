"""impulso: orbit and attitude of small satellites actuated by micro-thrusters.

    import impulso
    result = impulso.simulate(impulso.presets.get("thesis"))
    result.summary["final"]["a_m"], result.timeseries.to_pandas()

The Rust core (`impulso._core`) does the numbers; this package validates scenarios, compiles
them, wraps results, and provides the analytic maneuver calculator and the command line.
Most names are imported on first use, so `import impulso.scenario` stays light (no matplotlib).
"""

from __future__ import annotations

import importlib
from importlib.metadata import PackageNotFoundError
from importlib.metadata import version as _version

try:
    __version__ = _version("impulso")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0+unknown"

_EXPORTS = {
    "COLUMNS": "impulso.results",
    "Comparison": "impulso.results",
    "Result": "impulso.results",
    "Scenario": "impulso.scenario",
    "simulate_many": "impulso.simulate",
    "compare": "impulso.simulate",
    "PostImpulseOrbit": "impulso.engine.maneuver",
    "post_impulse_orbit": "impulso.engine.maneuver",
    "CancelledError": "impulso.errors",
    "FieldIssue": "impulso.errors",
    "ImpulsoError": "impulso.errors",
    "IntegrationError": "impulso.errors",
    "ReentryError": "impulso.errors",
    "ScenarioError": "impulso.errors",
    "SpecError": "impulso.errors",
}


# Eager: the function shares its name with its module, and importing the module
# (`from impulso.simulate import ...`) would otherwise leave `impulso.simulate` the module.
# It also imports impulso.engine, which installs the scenario model's engine checks
# (scenario/checks.py) before any submodule is used.
from impulso.simulate import simulate as simulate  # noqa: E402


def __getattr__(name: str):
    if name in _EXPORTS:
        value = getattr(importlib.import_module(_EXPORTS[name]), name)
        globals()[name] = value
        return value
    if name == "presets":
        return importlib.import_module("impulso.presets")
    raise AttributeError(f"module 'impulso' has no attribute {name!r}")


def CancelToken():
    """A flag a caller raises (`.cancel()`) to stop a running `simulate`."""
    from impulso.native import core

    return core().CancelToken()


__all__ = sorted([*_EXPORTS, "CancelToken", "__version__", "presets", "simulate"])

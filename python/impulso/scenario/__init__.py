"""The user's scenario: pydantic models (the one definition), YAML/JSON I/O, compilation."""

from impulso.errors import FieldIssue, ScenarioError
from impulso.scenario.models import (
    Attitude,
    Circular,
    CustomThruster,
    Environment,
    Firing,
    Integrator,
    Keplerian,
    Model,
    Orbit,
    Scenario,
    Spacecraft,
    StateVector,
    Thrusters,
    Zonal,
)


def load(source) -> Scenario:
    """A Scenario from a Scenario, a dict, YAML/JSON text or a file path."""
    import os

    # io (yaml) on first use: `import impulso` stays light
    from impulso.scenario.io import scenario_from_data, scenario_from_file, scenario_from_text

    if isinstance(source, Scenario):
        return source
    if isinstance(source, dict):
        return scenario_from_data(source)
    if isinstance(source, os.PathLike):
        return scenario_from_file(source)
    if isinstance(source, str):
        # A string with a newline or a brace is text; anything else names a file.
        if "\n" in source or source.lstrip().startswith("{"):
            return scenario_from_text(source)
        return scenario_from_file(source)
    raise ScenarioError(
        FieldIssue("", f"cannot read a scenario from {type(source).__name__}", "not_a_scenario", {})
    )


__all__ = [
    "Attitude",
    "Circular",
    "CustomThruster",
    "Environment",
    "FieldIssue",
    "Firing",
    "Integrator",
    "Keplerian",
    "Model",
    "Orbit",
    "Scenario",
    "ScenarioError",
    "Spacecraft",
    "StateVector",
    "Thrusters",
    "Zonal",
    "load",
]

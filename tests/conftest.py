"""Shared fixtures: the command line under typer's runner, and preset runs cached per session."""

from __future__ import annotations

import functools

import pytest
from typer.testing import CliRunner

from impulso.cli import app


@pytest.fixture
def cli():
    """cli("run", path, ...) -> click Result (exit_code, stdout, stderr, output)."""
    runner = CliRunner()

    def invoke(*args, input: str | None = None):
        return runner.invoke(app, [str(a) for a in args], input=input, catch_exceptions=False)

    return invoke


@functools.cache
def _preset_result(name: str):
    import impulso

    return impulso.simulate(impulso.presets.get(name))


@pytest.fixture(scope="session")
def preset_result():
    """preset_result("thesis") -> Result, computed once per session (results are read-only)."""
    return _preset_result

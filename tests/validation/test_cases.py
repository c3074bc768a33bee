"""Every closed-form validation case of `impulso.analysis.validation` passes (as `impulso validate` shows)."""

from __future__ import annotations

import pytest

from impulso.analysis.validation import run_cases


@pytest.fixture(scope="module")
def checks():
    return {c.name: c for c in run_cases()}


def test_every_case_is_there(checks):
    names = " ".join(checks)
    for word in (
        "thesis pulse",
        "precession",
        "energy",
        "Kepler",
        "RAAN",
        "libration",
        "along-track",
        "impulsive",
    ):
        assert word in names


def test_all_pass(checks):
    failed = {n: (c.expected, c.got, c.tolerance) for n, c in checks.items() if not c.passed}
    assert not failed


def test_impulsive_limit_converges(checks):
    errors = [checks[f"impulsive limit: Δa, {w} s pulse"].error for w in ("1", "0.1", "0.01")]
    assert errors[0] > errors[1] > errors[2]

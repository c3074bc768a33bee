"""The core's failures reach Python as impulso's own exceptions, never as a BaseException."""

import json

import pytest

from impulso import _core
from impulso.scenario.compile import compile_scenario
import impulso


def test_a_panic_in_the_core_is_an_impulso_error():
    # PyO3's PanicException derives from BaseException: `except Exception` would let it through.
    with pytest.raises(_core.ImpulsoError, match="internal error: probe") as info:
        _core._panic_probe()
    assert isinstance(info.value, Exception)
    assert info.value.reason == "probe"


def _problem(**changes):
    p = compile_scenario(impulso.presets.get("thesis"))
    p.update(changes)
    return json.dumps(p)


@pytest.mark.parametrize(
    "changes",
    [
        {"inertia_b": [[1e-320, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]},
        {"mass": 1e-308, "inertia_b": [[1e-311, 0, 0], [0, 1e-311, 0], [0, 0, 1e-311]]},
        {"inertia_b": [[1e-13, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]},
    ],
)
def test_a_singular_inertia_is_a_spec_error_not_a_panic(changes):
    # Such tensors once panicked at the inertia's inverse; the core now refuses them by name.
    with pytest.raises(_core.SpecError, match="inertia_b: is ill-conditioned") as info:
        _core.propagate(_problem(**changes))
    assert info.value.field == "inertia_b"


def test_a_tiny_but_regular_inertia_fails_as_an_integration_error():
    # 1e-200 kg·m² is invertible: the thesis pulse then spins it past any float, which the core
    # reports as a failed integration (the scenario's validation refuses it earlier, by name).
    with pytest.raises(_core.IntegrationError, match="non-finite"):
        _core.propagate(_problem(inertia_b=[[1e-200, 0, 0], [0, 1e-200, 0], [0, 0, 1e-200]]))

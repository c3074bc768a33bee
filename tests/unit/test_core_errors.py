"""The core's failures reach Python as impulso's own exceptions, never as a BaseException."""

import json
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import impulso
from impulso import _core
from impulso.engine.compile import compile_scenario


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


# ---------------------------------------------------------------- the core under any numbers


# Any float the JSON can carry, the extremes most of all.
_wild = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False, width=64),
    st.sampled_from(
        [0.0, -0.0, 1e-320, -1e-320, 1e-300, 1e300, -1e300, 1.7976931348623157e308, 5e-324]
    ),
)


@st.composite
def _mangled_problem(draw):
    """The thesis problem with a few of its numbers replaced by anything."""
    p = compile_scenario(impulso.presets.get("thesis"))
    p["duration"] = 1.0
    p["output_step"] = 0.25
    p["integrator"]["max_steps"] = 20_000  # keep a pathological but valid run short
    fields = draw(
        st.lists(
            st.sampled_from(
                [
                    "duration",
                    "output_step",
                    "mass",
                    "r_eci",
                    "v_eci",
                    "omega_b",
                    "inertia_b",
                    "thrust",
                    "q",
                    "step",
                    "rtol",
                    "com_b",
                    "firing",
                ]
            ),
            min_size=1,
            max_size=3,
            unique=True,
        )
    )
    for f in fields:
        if f in ("r_eci", "v_eci", "omega_b", "com_b"):
            p[f][draw(st.integers(0, 2))] = draw(_wild)
        elif f == "inertia_b":
            i, j = draw(st.integers(0, 2)), draw(st.integers(0, 2))
            p["inertia_b"][i][j] = draw(_wild)
        elif f == "thrust":
            p["thrusters"][0]["thrust"] = draw(_wild)
        elif f == "q":
            p["q_eci_from_b"][draw(st.integers(0, 3))] = draw(_wild)
        elif f == "step":
            p["integrator"] = {
                "method": draw(st.sampled_from(["rk4", "dopri5", "dop853"])),
                "step": draw(_wild),
                "max_steps": 20_000,
            }
        elif f == "rtol":
            p["integrator"]["rtol"] = draw(_wild)
        elif f == "firing":
            p["firings"] = [{"thruster": 0, "start": draw(_wild), "end": draw(_wild)}]
        else:
            p[f] = draw(_wild)
    return p


@settings(
    max_examples=int(os.environ.get("IMPULSO_FUZZ_EXAMPLES", 300)),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
    derandomize=not os.environ.get("IMPULSO_FUZZ_EXAMPLES"),
)
@given(problem=_mangled_problem())
def test_no_problem_panics_the_core(problem):
    """Whatever the numbers, the core answers with a result or one of impulso's errors, never
    a panic (PyO3's PanicException is a BaseException: `except Exception` would not catch it)."""
    try:
        columns, _stats = _core.propagate(json.dumps(problem))
    except _core.ImpulsoError as e:
        assert not str(e).startswith("internal error"), str(e)
    else:
        assert len(columns["t_s"]) >= 2

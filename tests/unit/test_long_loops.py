"""No input holds a worker: every kind of long loop in the core stops soon after its cancel token
is raised (the issue's 7.1: a propagation, fixed-step or adaptive, a controlled run, the batch,
a lifetime, a wait on flight software), and what the run finds on its way is reported: an rk4
step that turns the body more than a hundredth of a turn is a warning in summary.json naming
the time and the rate (integrators/rk4.rs in the core, "The turn of a step")."""

from __future__ import annotations

import copy
import json
import math
import socket
import threading
import time

import pytest

import impulso
from impulso.errors import CancelledError
from impulso.native import core
from impulso.presets import get

# The cancel is raised this long after the start; the call must be back within BOUND of it.
# The core reads the flag every 4096 steps at most (integrators' POLL_STEPS), every control
# period, and every 50 ms of a wait: milliseconds on this machine; the bound leaves room for a
# loaded one. Each run below would take 10 s or more uncancelled.
AFTER_S = 0.5
BOUND_S = 1.5

pytestmark = pytest.mark.timeout(120)


def thesis(**over) -> dict:
    d = get("thesis").to_dict()
    d.update(over)
    return d


def problem_of(d: dict) -> dict:
    return impulso.Scenario.from_dict(d).compile()


def cancelled_within(call, *, after: float = AFTER_S) -> float:
    """Runs `call(token)`, raises the token `after` s in; the seconds from the cancel to the return
    (the call must raise CancelledError)."""
    token = core().CancelToken()
    raised = {}

    def cancel():
        raised["at"] = time.monotonic()
        token.cancel()

    timer = threading.Timer(after, cancel)
    timer.start()
    try:
        with pytest.raises(CancelledError):
            call(token)
    finally:
        timer.cancel()
    assert "at" in raised, "the call returned before the cancel: not a long run"
    return time.monotonic() - raised["at"]


def propagate(problem: dict):
    return lambda token: core().propagate(json.dumps(problem), None, token)


def test_a_fixed_step_run_cancels():
    p = problem_of(
        thesis(duration_s=3000.0, output_step_s=10.0, integrator={"method": "rk4", "step_s": 0.001})
    )
    p["integrator"]["step"] = 1e-5  # 3e8 steps: a minute of work, past the scenario's estimate
    p["integrator"]["max_steps"] = 10**9
    assert cancelled_within(propagate(p)) < BOUND_S


def test_an_adaptive_run_cancels():
    d = thesis(
        duration_s=600_000.0, output_step_s=100.0, integrator={"method": "dop853", "rtol": 1e-12}
    )
    d["attitude"]["rate_rad_s"] = [0.0, 0.0, 9.0]
    assert cancelled_within(lambda tok: impulso.simulate(d, cancel=tok)) < BOUND_S


def test_a_controlled_run_cancels():
    d = get("cubesat-3u-control").to_dict()
    d.update(duration_s=20_000.0, output_step_s=20.0)
    d["control"]["rate_hz"] = 100.0
    assert cancelled_within(lambda tok: impulso.simulate(d, cancel=tok)) < BOUND_S


def test_the_batch_cancels():
    d = thesis(
        duration_s=1900.0, output_step_s=100.0, integrator={"method": "rk4", "step_s": 0.0001}
    )
    runs = [copy.deepcopy(d) for _ in range(16)]
    assert cancelled_within(lambda tok: impulso.simulate_many(runs, cancel=tok)) < BOUND_S


def test_a_lifetime_cancels():
    from impulso.analysis.lifetime import lifetime, lifetime_problem

    d = impulso.Scenario.from_file("examples/lifetime-3u.yaml").to_dict()
    d["orbit"]["circular"]["altitude_km"] = 700.0  # decades: the run is long
    # The compile tabulates the Earth's orientation over the century once (seconds, in Python,
    # before the core is called): done first, so that what is timed is the core's loop.
    lifetime_problem(
        impulso.Scenario.from_dict(d),
        max_years=100.0,
        stop_altitude_km=100.0,
        row_step_s=6 * 3600.0,
    )
    assert cancelled_within(lambda tok: lifetime(d, max_years=100.0, cancel=tok)) < BOUND_S


def test_ramping_valves_late_in_a_long_run_cancel():
    # Pairs that push without a torque (1 and 2), ramping, through the run.
    firings = [
        {"thruster": k, "start_s": 250.0 * (n + 1), "end_s": 250.0 * (n + 1) + 0.2}
        for n in range(2000)
        for k in (1, 2)
    ]
    d = thesis(
        duration_s=600_000.0,
        output_step_s=100.0,
        firings=firings,
        integrator={"method": "dop853", "rtol": 1e-12},
    )
    d["thrusters"].update(thrust_N=0.01, ramp_up_s=1e-3, ramp_down_s=2e-3)
    d["attitude"]["rate_rad_s"] = [0.0, 0.0, 9.0]
    assert cancelled_within(lambda tok: impulso.simulate(d, cancel=tok)) < BOUND_S


def _sil(**external) -> dict:
    d = get("cubesat-3u-control").to_dict()
    d.update(duration_s=20.0, output_step_s=1.0)
    d["control"]["law"] = "external"
    d["control"].pop("gains", None)
    d["control"]["external"] = external
    return d


def _port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_a_wait_on_silent_flight_software_cancels():
    port = _port()
    d = _sil(listen=f"tcp://127.0.0.1:{port}", timeout_s=60.0, wait_s=60.0)
    sock = {}

    def connect_and_say_nothing():
        from impulso.sil.client import connect

        sock["s"] = connect(f"tcp://127.0.0.1:{port}")

    threading.Thread(target=connect_and_say_nothing, daemon=True).start()
    try:
        assert cancelled_within(lambda tok: impulso.simulate(d, cancel=tok)) < BOUND_S
    finally:
        if "s" in sock:
            sock["s"].close()


def test_a_real_time_run_at_a_low_speed_cancels_in_its_pacing():
    # At 0.001 simulated seconds a second, the second period is due 100 s after the first: the
    # pacing waits, and watches the flag while it does.
    from impulso.sil import run

    port = _port()
    d = _sil(listen=f"tcp://127.0.0.1:{port}", realtime=True, speed=0.001, wait_s=60.0)
    client = threading.Thread(
        target=lambda: _quietly(run, f"tcp://127.0.0.1:{port}", lambda s: [0.0] * 8), daemon=True
    )
    client.start()
    assert cancelled_within(lambda tok: impulso.simulate(d, cancel=tok), after=1.0) < BOUND_S


def _quietly(fn, *args):
    try:
        fn(*args)
    except OSError:
        pass  # impulso stopped: the connection is gone


# ---------------------------------------------------------------- the turn of an rk4 step


def spin_up(step_s: float, duration_s: float):
    """A 3U at rest, thrusters 1 and 6 on from 0 to the end (a pure couple about body y, 2cF =
    3.4 mN·m on I_y = 0.0419 kg·m²: α = 0.0812 rad/s², ω = α t exactly), no gravity gradient,
    rk4 at `step_s`: (the Result, α). The firings are the compiled problem's (the scenario's
    pre-run estimate, engine/cost.py, would refuse the spin it leads to)."""
    from impulso.results import Result

    d = get("cubesat-3u").to_dict()
    d.update(duration_s=duration_s, output_step_s=1.0, firings=[])
    d["thrusters"] = {"layout": "cube8", "thrust_N": 0.01}  # no Isp: the inertia stays
    d["attitude"]["rate_rad_s"] = [0.0, 0.0, 0.0]
    d["environment"] = {"gravity": {"zonal": 2}, "gravity_gradient": False}
    d["integrator"] = {"method": "rk4", "step_s": step_s}
    s = impulso.Scenario.from_dict(d)
    p = s.compile()
    p["firings"] = [{"thruster": k, "start": 0.0, "end": duration_s} for k in (0, 5)]
    alpha = 2 * 0.17 * 0.01 / s.spacecraft.inertia_b()[1][1]
    return (lambda: Result(s, p, *core().propagate(json.dumps(p), None, None))), alpha


def test_a_spin_up_past_a_hundredth_of_a_turn_a_step_is_a_warning_with_its_time(tmp_path):
    run, alpha = spin_up(0.1, 30.0)
    res = run()
    t_star = 2 * math.pi / 100 / (alpha * 0.1)  # α t h = a hundredth of a turn
    (w,) = res.summary["warnings"]
    assert w["field"] == "integrator.step_s" and w["code"] == "fast_turn"
    assert t_star <= w["params"]["t_s"] < t_star + 0.1 + 1e-9
    assert w["params"]["rate_rad_s"] == pytest.approx(alpha * w["params"]["t_s"], rel=1e-9)
    assert f"t = {w['params']['t_s']:.6g} s" in w["msg"]
    res.save(tmp_path, report=False)
    assert json.loads((tmp_path / "summary.json").read_text())["warnings"] == [w]


def test_past_rk4s_limit_the_run_stops_naming_the_time_and_the_rate():
    from impulso.errors import IntegrationError

    run, alpha = spin_up(1.0, 100.0)
    with pytest.raises(
        IntegrationError, match=r"the body turns at \d+\.\d+ rad/s.*past RK4's limit"
    ) as e:
        run()
    t_stop = 2 * math.sqrt(2) / alpha  # 2√2 rad a step of 1 s: 34.8 s, at the next step's end
    assert t_stop <= e.value.t < t_stop + 1.0 + 1e-9


def test_a_run_that_turns_slowly_has_no_warning():
    run, _ = spin_up(0.1, 5.0)
    assert run().summary["warnings"] == []

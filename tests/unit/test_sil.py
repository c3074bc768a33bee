"""Flight software in the loop (docs/sil.md): the external law over TCP, with the Python client
and the C example client, against the built-in law it mirrors; and every way the flight
software can fail, answered with a message and never a wedged run."""

import copy
import math
import shutil
import socket
import subprocess
import threading
from pathlib import Path

import numpy as np
import pytest

import impulso
from impulso.errors import ImpulsoError
from impulso.sil import PdMirror, run, wire
from impulso.sil.client import connect

ROOT = Path(__file__).resolve().parents[2]
BASE = {
    "name": "sil",
    "duration_s": 20.0,
    "output_step_s": 0.5,
    "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
    "thrusters": {"layout": "cube8", "thrust_N": 0.01, "isp_s": 60.0, "min_on_time_s": 0.0},
    "orbit": {"circular": {"altitude_km": 500.0, "inclination_deg": 51.6}},
    "attitude": {
        "yaw_deg": 5.0,
        "pitch_deg": -3.0,
        "roll_deg": 2.0,
        "rate_rad_s": [0.002, -0.003, 0.001],
    },
    "control": {
        "rate_hz": 10.0,
        "gains": {"bandwidth_hz": 0.05, "damping": 0.9},
        "modes": [{"at_s": 0.0, "mode": "hold", "reference": "lvlh"}],
    },
}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def external(d: dict, port: int, **settings) -> impulso.Scenario:
    d = copy.deepcopy(d)
    d["control"].update(
        law="external", external={"listen": f"tcp://127.0.0.1:{port}", "wait_s": 20.0, **settings}
    )
    return impulso.Scenario.from_dict(d)


def serve(target, *args) -> threading.Thread:
    box = {}

    def body():
        try:
            box["answered"] = target(*args)
        except BaseException as e:
            box["error"] = e

    t = threading.Thread(target=body, daemon=True)
    t.box = box
    t.start()
    return t


def test_the_python_client_mirroring_pd_flies_the_built_in_trajectory():
    builtin = impulso.simulate(impulso.Scenario.from_dict(BASE))
    port = free_port()
    s = impulso.Scenario.from_dict(BASE)
    law = PdMirror(bandwidth_hz=0.05, damping=0.9, inertia_b=s.spacecraft.inertia_b(), mass_kg=4.0)
    client = serve(lambda: run(f"tcp://127.0.0.1:{port}", law, setup=law.setup))
    sil = impulso.simulate(external(BASE, port))
    client.join(10)
    assert client.box.get("answered") == 200, client.box  # 20 s at 10 Hz
    c = sil.summary["control"]
    assert c["external"] == {"exchanges": 200, "late": 0}
    # The same law on both sides of the wire, two implementations' rounding apart (ideal valves:
    # no minimum pulse whose threshold a last bit could tip).
    for name in ("roll_deg", "pitch_deg", "yaw_deg"):
        assert (
            np.max(np.abs(np.asarray(sil.columns[name]) - np.asarray(builtin.columns[name]))) < 1e-6
        ), name
    assert sil.summary["propellant_kg"] == pytest.approx(builtin.summary["propellant_kg"], rel=1e-6)
    assert c["pulses"] == builtin.summary["control"]["pulses"]


def test_no_flight_software_is_a_message_after_the_wait():
    with pytest.raises(ImpulsoError, match="nothing connected"):
        impulso.simulate(external(BASE, free_port(), wait_s=0.3))


def _raw_client(port: int, answer):
    """A hand-made flight software: `answer(seq, sensors payload) -> bytes or None` (None: stay silent)."""
    sock = connect(f"tcp://127.0.0.1:{port}")
    try:
        while True:
            head = sock.recv(wire.HEADER.size, socket.MSG_WAITALL)
            if len(head) < wire.HEADER.size:
                return
            kind, length = wire.unpack_header(head)
            payload = sock.recv(length, socket.MSG_WAITALL) if length else b""
            if kind == wire.SENSORS:
                seq = wire.SENSORS_BODY.unpack(payload)[0]
                reply = answer(seq, payload)
                if reply is not None:
                    sock.sendall(reply)
            elif kind == wire.BYE:
                return
    finally:
        sock.close()


@pytest.mark.parametrize(
    "answer, message",
    [
        (lambda seq, _: wire.command(seq, [0.0] * 7), "for 7 thrusters"),
        (lambda seq, _: wire.command(seq, [0.5] + [0.0] * 7), "outside 0..0.1"),
        (lambda seq, _: wire.command(seq, [math.nan] + [0.0] * 7), "outside 0..0.1"),
        (lambda seq, _: wire.command(seq + 5, [0.0] * 8), "before it was sent"),
        (lambda seq, _: b"\0" * 12, "not an impulso SIL message"),
        (lambda seq, _: None, "no COMMAND within 0.2 s"),
        # A partial frame, the socket kept open: the rest is waited for within timeout_s.
        (
            lambda seq, _: wire.command(seq, [0.0] * 8)[:6],
            "sent 6 bytes of a message and not the rest within 0.2 s",
        ),
        (
            lambda seq, _: wire.command(seq, [0.0] * 8)[: wire.HEADER.size + 20],
            "sent 32 bytes of a message",
        ),
        # Protocol errors are named as such, not as a silence.
        (
            lambda seq, _: wire.pack(wire.COMMAND, wire.COMMAND_HEAD.pack(seq, 8, 7) + bytes(64)),
            "COMMAND with reserved = 7",
        ),
        (lambda seq, _: wire.command(seq - 1, [0.0] * 8), "COMMAND sequence 0 after 1"),
        (lambda seq, _: wire.command(seq, [0.0] * 8) * 2, "COMMAND sequence 1 after 2"),
    ],
)
def test_a_misbehaving_flight_software_is_named_and_the_run_stops(answer, message):
    import time

    port = free_port()
    client = serve(_raw_client, port, answer)
    started = time.monotonic()
    with pytest.raises(ImpulsoError, match=message):
        impulso.simulate(external(BASE, port, timeout_s=0.2))
    assert (
        time.monotonic() - started < 5.0
    )  # the connection, the HELLO, a few periods: no wait beyond
    client.join(5)


def test_a_pulse_shorter_than_the_minimum_is_refused():
    d = copy.deepcopy(BASE)
    d["thrusters"]["min_on_time_s"] = 0.01
    port = free_port()
    client = serve(_raw_client, port, lambda seq, _: wire.command(seq, [0.005] + [0.0] * 7))
    with pytest.raises(ImpulsoError, match="shorter than the minimum on-time"):
        impulso.simulate(external(d, port))
    client.join(5)


def test_in_real_time_a_late_answer_holds_the_last_command_and_is_counted():
    import time

    def answer(seq, _):
        if seq % 4 == 0:
            time.sleep(0.15)  # past the period's end (0.1 s at speed 1)
        return wire.command(seq, [0.0] * 8)

    d = copy.deepcopy(BASE)
    d["duration_s"] = 2.0
    port = free_port()
    client = serve(_raw_client, port, answer)
    started = time.monotonic()
    res = impulso.simulate(external(d, port, realtime=True, speed=1.0))
    wall = time.monotonic() - started
    client.join(5)
    x = res.summary["control"]["external"]
    assert x["exchanges"] == 20
    assert 3 <= x["late"] <= 6, x  # every fourth period, and whatever a slow machine adds
    assert wall >= 1.9  # paced to the clock: 2 s simulated at speed 1


def test_a_cancel_stops_a_run_waiting_for_flight_software():
    from impulso.native import core

    token = core().CancelToken()
    threading.Timer(0.3, token.cancel).start()
    with pytest.raises(impulso.errors.CancelledError):
        impulso.simulate(external(BASE, free_port(), wait_s=30.0), cancel=token)


def test_the_server_refuses_the_external_law():
    from impulso.server.limits import Limits, check_scenario

    issues = check_scenario(external(BASE, 5555), Limits())
    assert any(i["field"] == "control.law" for i in issues)


@pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler")
def test_the_c_example_client_detumbles_the_vehicle(tmp_path):
    exe = tmp_path / "sil_client"
    subprocess.run(
        [
            "cc",
            "-std=c99",
            "-O2",
            "-Wall",
            "-Werror",
            "-o",
            str(exe),
            str(ROOT / "examples/sil/client.c"),
            "-lm",
        ],
        check=True,
    )
    d = copy.deepcopy(BASE)
    d["attitude"]["rate_rad_s"] = [0.05, -0.05, 0.05]
    d["duration_s"] = 60.0
    d["control"]["modes"] = []
    port = free_port()
    proc = subprocess.Popen([str(exe), "127.0.0.1", str(port)], stdout=subprocess.PIPE, text=True)
    try:
        res = impulso.simulate(external(d, port))
        stdout, _ = proc.communicate(timeout=10)
    finally:
        proc.kill()
    assert proc.returncode == 0, stdout
    assert "periods answered: 600" in stdout
    w = [res.columns[k][-1] for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s")]
    assert math.hypot(*w) < 0.1 * math.hypot(0.05, 0.05, 0.05), w


def test_with_the_magnetic_field_the_packets_carry_b_in_body_axes():
    # The magnetometer's reading: IGRF in body axes at the period's start, the time series' b
    # columns at the same instants (rows every 0.5 s, periods every 0.1 s).
    d = copy.deepcopy(BASE)
    d["duration_s"] = 2.0
    d["environment"] = {"magnetic": {}}
    seen = []

    def law(s):
        seen.append((s.t_s, s.b_field_b))
        return [0.0] * 8

    port = free_port()
    client = serve(lambda: run(f"tcp://127.0.0.1:{port}", law))
    res = impulso.simulate(external(d, port))
    client.join(10)
    assert client.box.get("answered") == 20, client.box
    rows = {round(t, 6): k for k, t in enumerate(res.columns["t_s"])}
    checked = 0
    for t, b in seen:
        k = rows.get(round(t, 6))
        if k is None:
            continue
        b_row = np.array([res.columns[f"b_{a}_T"][k] for a in "xyz"])
        assert 2e-5 < np.linalg.norm(b_row) < 6e-5  # tens of microtesla in low orbit
        assert np.allclose(b, b_row, rtol=1e-9, atol=1e-15), (t, b, b_row)
        checked += 1
    assert checked >= 4

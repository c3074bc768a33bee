"""SIL lockstep round trips a second over loopback (not a test).

    python benches/sil_roundtrip.py [SECONDS]

Flies SECONDS (default 300) of a 3U at 100 Hz with the external law, answered by (1) a Python
client that returns closed valves, (2) the Python client running PdMirror (the built-in PD law
written again in Python, the core's allocation through the bindings), and (3) the C example
client (examples/sil/client.c, compiled here with cc -O2). Prints exchanges a second and the
microseconds of one round trip (impulso's SENSORS out, the COMMAND back, and the period's
propagation), against the built-in PD law's control updates a second on the same run.
"""

from __future__ import annotations

import copy
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import impulso
from impulso.sil import PdMirror, run

ROOT = Path(__file__).resolve().parents[1]
RATE_HZ = 100.0


def scenario(seconds: float, port: int | None) -> impulso.Scenario:
    d = {
        "name": "sil-bench",
        "duration_s": seconds,
        "output_step_s": 1.0,
        "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
        "thrusters": {"layout": "cube8", "thrust_N": 0.01, "isp_s": 60.0},
        "orbit": {"circular": {"altitude_km": 500.0}},
        "attitude": {"rate_rad_s": [0.0, -0.0011, 0.0]},
        "control": {
            "rate_hz": RATE_HZ,
            "gains": {"bandwidth_hz": 0.05},
            "modes": [{"at_s": 0.0, "mode": "hold", "reference": "lvlh"}],
        },
    }
    if port is not None:
        d = copy.deepcopy(d)
        d["control"].update(law="external", external={"listen": f"tcp://127.0.0.1:{port}"})
    return impulso.Scenario.from_dict(d)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def timed_run(s: impulso.Scenario) -> tuple[float, int]:
    t0 = time.perf_counter()
    res = impulso.simulate(s)
    return time.perf_counter() - t0, res.summary["control"].get("external", {}).get("exchanges", 0)


def with_thread(seconds: float, law, setup=None) -> tuple[float, int]:
    port = free_port()
    t = threading.Thread(
        target=run, args=(f"tcp://127.0.0.1:{port}", law), kwargs={"setup": setup}, daemon=True
    )
    t.start()
    out = timed_run(scenario(seconds, port))
    t.join(10)
    return out


def main(seconds: float) -> None:
    periods = int(seconds * RATE_HZ)
    wall, _ = timed_run(scenario(seconds, None))
    print(f"{seconds:g} s at {RATE_HZ:g} Hz: {periods} control periods")
    print(
        f"  built-in pd            {periods / wall:10.0f} updates/s   {1e6 * wall / periods:8.1f} µs each"
    )
    wall, n = with_thread(seconds, lambda s: [0.0] * 8)
    print(f"  python, valves shut    {n / wall:10.0f} exchanges/s {1e6 * wall / n:8.1f} µs each")
    sc = scenario(seconds, None)
    law = PdMirror(bandwidth_hz=0.05, damping=0.9, inertia_b=sc.spacecraft.inertia_b(), mass_kg=4.0)
    wall, n = with_thread(seconds, law, law.setup)
    print(f"  python, PdMirror       {n / wall:10.0f} exchanges/s {1e6 * wall / n:8.1f} µs each")
    if shutil.which("cc") is None:
        print("  C client: no cc here")
        return
    with tempfile.TemporaryDirectory() as tmp:
        exe = Path(tmp) / "sil_client"
        subprocess.run(
            ["cc", "-std=c99", "-O2", "-o", str(exe), str(ROOT / "examples/sil/client.c"), "-lm"],
            check=True,
        )
        port = free_port()
        proc = subprocess.Popen([str(exe), "127.0.0.1", str(port)], stdout=subprocess.DEVNULL)
        wall, n = timed_run(scenario(seconds, port))
        proc.wait(10)
    print(f"  C example client       {n / wall:10.0f} exchanges/s {1e6 * wall / n:8.1f} µs each")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 300.0)

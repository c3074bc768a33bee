"""What `pip install impulso` gives a user, tried as a user would: the built wheel installed with
its own declared dependencies (resolved by pip against constraints.txt, nothing borrowed from
this development virtualenv) into a fresh virtualenv, first with no extras, then with `[server]`
only, and every preset and command run from it.

With no extras every preset runs, and `validate`, `maneuver`, `layout`, `plan`, `lifetime`,
`run --export`, `sil` (with the Python client) work; what needs an extra (`serve`, `mc`,
`Result.to_pandas`/`to_polars`/`to_xarray`) says which in one line, exit 1, never an internal
error. With `[server]` the page is served and the control preset runs through the HTTP API.

Skipped, with the reason, until `make wheel` has written target/wheels/impulso-*.whl (`make test`
does). The virtualenvs need the package index (or pip's cache): this machine's registries.
"""

from __future__ import annotations

import json
import os
import re
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

import impulso

ROOT = Path(__file__).parents[2]
WHEELS = sorted(
    (ROOT / "target" / "wheels").glob(f"impulso-{impulso.__version__}-*.whl"),
    key=lambda p: p.stat().st_mtime,
)
pytestmark = [
    pytest.mark.skipif(
        not WHEELS, reason="no wheel in target/wheels: run `make wheel` (make test does)"
    ),
    pytest.mark.timeout(900),
]
PRESETS = (
    "thesis",
    "thesis-single",
    "thesis-opposite",
    "thesis-collinear",
    "cubesat-1u",
    "cubesat-3u",
    "cubesat-6u",
    "cubesat-3u-control",
)
# What the command line may print for a missing extra: one line naming it.
NEEDS_EXTRA = re.compile(r"^error: .* pip install 'impulso\[(\w+)\]'\n$")


def _venv(where: Path, extra: str = "") -> Path:
    subprocess.run([sys.executable, "-m", "venv", str(where)], check=True)
    py = where / "bin" / "python"
    # A clean environment: no PYTHONPATH or virtualenv of ours leaks in.
    env = {
        k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV", "PYTHONHOME")
    }
    r = subprocess.run(
        [
            str(py),
            "-m",
            "pip",
            "install",
            "-q",
            "--disable-pip-version-check",
            "-c",
            str(ROOT / "constraints.txt"),
            f"{WHEELS[-1]}{extra}",
        ],
        capture_output=True,
        text=True,
        env=env,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    return where


@pytest.fixture(scope="module")
def bare(tmp_path_factory) -> Path:
    return _venv(tmp_path_factory.mktemp("bare") / "venv")


@pytest.fixture(scope="module")
def with_server(tmp_path_factory) -> Path:
    return _venv(tmp_path_factory.mktemp("server") / "venv", "[server]")


class User:
    """Runs commands of one virtualenv in a working directory of its own."""

    def __init__(self, venv: Path, cwd: Path):
        self.venv, self.cwd = venv, cwd
        self.env = {
            k: v
            for k, v in os.environ.items()
            if k not in ("PYTHONPATH", "VIRTUAL_ENV", "IMPULSO_DEBUG")
        }
        self.env["PATH"] = f"{venv / 'bin'}{os.pathsep}{self.env.get('PATH', '')}"

    def __call__(
        self, *args: str, stdin: str | None = None, timeout: float = 300
    ) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(self.venv / "bin" / "impulso"), *args],
            cwd=self.cwd,
            input=stdin,
            capture_output=True,
            text=True,
            env=self.env,
            timeout=timeout,
        )

    def python(self, code: str, timeout: float = 300) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(self.venv / "bin" / "python"), "-c", code],
            cwd=self.cwd,
            capture_output=True,
            text=True,
            env=self.env,
            timeout=timeout,
        )

    def ok(self, *args: str, **kw) -> str:
        r = self(*args, **kw)
        assert r.returncode == 0, (
            f"impulso {' '.join(args)}: exit {r.returncode}\n{r.stderr[-2000:]}"
        )
        assert "internal error" not in r.stderr and "Traceback" not in r.stderr, r.stderr
        return r.stdout


def _needs_extra(r: subprocess.CompletedProcess, extra: str) -> None:
    assert r.returncode == 1, (r.returncode, r.stdout[-500:], r.stderr[-2000:])
    m = NEEDS_EXTRA.match(r.stderr)
    assert m and m.group(1) == extra, r.stderr


def test_the_bare_install_has_no_extra_and_is_the_wheels(bare, tmp_path):
    u = User(bare, tmp_path)
    r = u.python(
        "import importlib.util as u, impulso; print(impulso.__file__); "
        "print([m for m in ('scipy', 'fastapi', 'dask', 'pandas', 'pytest') if u.find_spec(m)])"
    )
    assert r.returncode == 0, r.stderr
    where, found = r.stdout.splitlines()
    assert Path(where).is_relative_to(bare), where
    assert found == "[]", f"the bare install has {found}: the test would not see what a user misses"


@pytest.mark.parametrize("preset", PRESETS)
def test_every_preset_runs_from_the_bare_install(bare, tmp_path, preset):
    u = User(bare, tmp_path)
    scenario = u.ok("new", "--preset", preset)
    (tmp_path / "s.yaml").write_text(scenario)
    u.ok("validate")  # the scenario's own check is part of run; `validate` is the closed-form table
    table = u.ok("run", "s.yaml", "--out", "out")
    assert "final state" in table
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["rows"] > 1
    assert (tmp_path / "out" / "report.png").stat().st_size > 10_000


def test_every_command_runs_from_the_bare_install(bare, tmp_path):
    u = User(bare, tmp_path)
    (tmp_path / "thesis.yaml").write_text(u.ok("new", "--preset", "thesis"))
    (tmp_path / "control.yaml").write_text(u.ok("new", "--preset", "cubesat-3u-control"))
    assert "pass" in u.ok("validate")
    assert "semi-major axis" in u.ok(
        "maneuver", "--altitude-km", "1000", "--dv-m-s", "0.01", "--angle-deg", "0"
    )
    u.ok("layout", "control.yaml", "--out", "lay")
    assert (tmp_path / "lay" / "layout.png").exists()
    json.loads(u.ok("layout", "thesis.yaml", "--json"))
    u.ok("plan", "control.yaml", "--target", "delta_a_m=100", "--out", "plan")
    assert "plan" in json.loads((tmp_path / "plan" / "summary.json").read_text())
    u.ok("lifetime", str(ROOT / "examples" / "lifetime-3u.yaml"), "--out", "life")
    assert (tmp_path / "life" / "lifetime.png").exists()
    u.ok("run", "thesis.yaml", "--out", "exp", "--export", "oem,aem,czml")
    for name in ("trajectory.oem", "attitude.aem", "scene.czml"):
        assert any(p.name.endswith(name.split(".")[-1]) for p in (tmp_path / "exp").iterdir()), name
    u.ok("presets")
    u.ok("--version")


def test_what_needs_an_extra_names_it_in_one_line(bare, tmp_path):
    u = User(bare, tmp_path)
    (tmp_path / "thesis.yaml").write_text(u.ok("new", "--preset", "thesis"))
    (tmp_path / "d.yaml").write_text(
        "vary:\n  thrusters.thrust_N: {normal: {sigma_pct: 5}}\n"
        "  firings[*].start_s: {normal: {sigma: 0.002}}\n"
    )
    _needs_extra(u("serve", "--port", "9"), "server")
    _needs_extra(
        u("mc", "thesis.yaml", "--dispersions", "d.yaml", "--samples", "20", "--out", "mc"),
        "campaign",
    )
    assert not (tmp_path / "mc" / "samples.parquet").exists()
    for method, extra in (
        ("to_pandas", "pandas"),
        ("to_polars", "polars"),
        ("to_xarray", "xarray"),
    ):
        r = u.python(
            f"import impulso\nr = impulso.simulate(impulso.Scenario.from_file('thesis.yaml'))\n"
            f"try:\n    r.{method}()\nexcept impulso.errors.MissingExtraError as e:\n    print(e)\n"
        )
        assert r.returncode == 0, r.stderr[-2000:]
        assert f"pip install 'impulso[{extra}]'" in r.stdout, (method, r.stdout)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


SIL_CLIENT = """
import sys
from impulso.sil import PdMirror, run
law = PdMirror(bandwidth_hz=0.05, damping=0.9, inertia_b=[[0.0419, 0, 0], [0, 0.0419, 0], [0, 0, 0.00667]], mass_kg=4.0)
for _ in range(100):
    try:
        print(run(sys.argv[1], law, setup=law.setup))
        break
    except OSError:
        import time; time.sleep(0.1)
"""


def test_flight_software_in_the_loop_from_the_bare_install(bare, tmp_path):
    u = User(bare, tmp_path)
    scenario = {
        "name": "sil",
        "duration_s": 5.0,
        "output_step_s": 0.5,
        "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
        "thrusters": {"layout": "cube8", "thrust_N": 0.01, "isp_s": 60.0},
        "orbit": {"circular": {"altitude_km": 500.0}},
        "control": {"rate_hz": 10.0, "modes": [{"at_s": 0.0, "mode": "hold", "reference": "lvlh"}]},
    }
    (tmp_path / "sil.json").write_text(json.dumps(scenario))
    (tmp_path / "client.py").write_text(SIL_CLIENT)
    address = f"tcp://127.0.0.1:{_free_port()}"
    sim = subprocess.Popen(
        [str(bare / "bin" / "impulso"), "sil", "sil.json", "--listen", address, "--out", "o"],
        cwd=tmp_path,
        env=u.env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    client = subprocess.run(
        [str(bare / "bin" / "python"), "client.py", address],
        cwd=tmp_path,
        env=u.env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    _out, err = sim.communicate(timeout=120)
    assert sim.returncode == 0, err[-2000:]
    assert client.returncode == 0 and client.stdout.strip() == "50", (
        client.stdout,
        client.stderr[-2000:],
    )
    assert (
        json.loads((tmp_path / "o" / "summary.json").read_text())["control"]["external"][
            "exchanges"
        ]
        == 50
    )


def _get(url: str) -> tuple[int, str, bytes]:
    with urllib.request.urlopen(url, timeout=10) as r:
        return r.status, r.headers.get("content-type", ""), r.read()


def _post(url: str, body: dict) -> tuple[int, dict]:
    req = urllib.request.Request(
        url, data=json.dumps(body).encode(), headers={"content-type": "application/json"}
    )
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())


def test_the_server_extra_serves_the_page_and_runs_the_control_preset(with_server, tmp_path):
    u = User(with_server, tmp_path)
    found = u.python(
        "import importlib.util as u; print([m for m in ('scipy', 'dask', 'pandas') if u.find_spec(m)])"
    )
    assert found.stdout.strip() == "[]", found.stdout
    port = _free_port()
    proc = subprocess.Popen(
        [
            str(with_server / "bin" / "impulso"),
            "serve",
            "--host",
            "127.0.0.1",
            "--port",
            str(port),
            "--data-dir",
            str(tmp_path / "data"),
            "--no-build",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        cwd=tmp_path,
        env=u.env,
    )
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                status, ctype, page = _get(base + "/")
                break
            except OSError:
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise AssertionError(
                        f"impulso serve did not come up: {proc.stdout.read() if proc.poll() is not None else ''}"
                    ) from None
                time.sleep(0.2)
        assert status == 200 and ctype.startswith("text/html")
        asset = re.search(r'src="(/assets/[^"]+\.js)"', page.decode())
        assert asset, page[:300]  # the built app, not the API-only notice
        assert _get(base + asset.group(1))[0] == 200
        _, _, preset = _get(base + "/api/presets/cubesat-3u-control")
        status, answer = _post(base + "/api/runs", json.loads(preset))
        assert status == 202, answer
        run = answer["id"]
        deadline = time.monotonic() + 120
        while True:
            state = json.loads(_get(f"{base}/api/runs/{run}")[2])
            if state["status"] in ("done", "failed", "cancelled") or time.monotonic() > deadline:
                break
            time.sleep(0.2)
        assert state["status"] == "done", state
        summary = json.loads(_get(f"{base}/api/runs/{run}/summary")[2])
        assert summary["control"]["pulses"], summary["control"]
        # a campaign needs the campaign extra: the API says so, naming it
        status, answer = _post(
            base + "/api/campaigns",
            {
                "scenario": json.loads(preset),
                "samples": 4,
                "dispersions": {"vary": {"thrusters.thrust_N": {"normal": {"sigma_pct": 5}}}},
            },
        )
        assert status in (202, 422, 503), answer
        if status != 202:
            assert "impulso[campaign]" in json.dumps(answer), answer
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()

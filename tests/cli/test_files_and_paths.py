"""Files a user names on the command line: every command reads them to a bound (a device such as
/dev/zero is refused, not read until the kernel steps in), standard input that is not UTF-8 is
a message, and an output directory that cannot be made is refused before any work, naming the
option. Real processes: /dev/zero and raw bytes on standard input are what a user gives."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import impulso

IMPULSO = [sys.executable, "-m", "impulso.cli"]
ROOT = Path(__file__).parents[2]
LIFETIME = str(ROOT / "examples" / "lifetime-3u.yaml")


def impulso_cli(
    *args, stdin: bytes | None = None, cwd=None, timeout: float = 60
) -> subprocess.CompletedProcess:
    return subprocess.run(
        [*IMPULSO, *map(str, args)], input=stdin, capture_output=True, cwd=cwd, timeout=timeout
    )


def one_error_line(r: subprocess.CompletedProcess, code: int, *words: str) -> str:
    err = r.stderr.decode()
    assert r.returncode == code, (r.returncode, err[-2000:])
    assert "Traceback" not in err and "internal error" not in err, err
    lines = [ln for ln in err.splitlines() if ln.startswith("error: ")]
    assert len(lines) == 1, err
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("files")
    (d / "thesis.yaml").write_text(impulso.presets.get("thesis").to_yaml())
    (d / "control.yaml").write_text(impulso.presets.get("cubesat-3u-control").to_yaml())
    (d / "d.yaml").write_text("vary:\n  thrusters.thrust_N: {normal: {sigma_pct: 5}}\n")
    return d


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="no /dev/zero on this system")
@pytest.mark.parametrize(
    "args",
    [
        ("run", "/dev/zero"),
        ("layout", "/dev/zero"),
        ("lifetime", "/dev/zero"),
        ("plan", "/dev/zero", "--target", "delta_a_m=1"),
        ("sil", "/dev/zero"),
        ("mc", "/dev/zero", "--dispersions", "d.yaml", "--out", "mc"),
        ("mc", "thesis.yaml", "--dispersions", "/dev/zero", "--out", "mc"),
        ("new", "--tle", "/dev/zero"),
    ],
    ids=lambda a: " ".join(a),
)
def test_a_device_without_end_is_read_to_a_bound(files, args):
    r = impulso_cli(*args, cwd=files, timeout=60)
    one_error_line(r, 2, "/dev/zero")


@pytest.mark.parametrize("command", ["run", "lifetime", "layout", "plan"])
def test_standard_input_that_is_not_utf8_is_a_message(files, command):
    extra = ("--target", "delta_a_m=1") if command == "plan" else ()
    r = impulso_cli(command, "-", *extra, stdin=b"name: \xff\xfe\n", cwd=files)
    one_error_line(r, 2, "<stdin>", "not UTF-8", "0xff")


@pytest.mark.skipif(
    not Path("/proc").is_dir(), reason="needs /proc, where no directory can be made"
)
@pytest.mark.parametrize(
    "args",
    [
        ("run", "thesis.yaml"),
        ("lifetime", LIFETIME),
        ("plan", "control.yaml", "--target", "delta_a_m=100"),
        ("layout", "thesis.yaml"),
        ("mc", "thesis.yaml", "--dispersions", "d.yaml", "--samples", "4"),
        ("sil", "control.yaml"),
    ],
    ids=lambda a: a[0],
)
def test_an_output_directory_that_cannot_be_made_is_refused_before_the_work(files, args):
    r = impulso_cli(*args, "--out", "/proc/impulso", cwd=files, timeout=120)
    line = one_error_line(r, 2, "--out", "/proc/impulso")
    assert "cannot make the directory" in line


def test_an_output_path_that_is_a_file_is_refused(files):
    r = impulso_cli("run", "thesis.yaml", "--out", "thesis.yaml", cwd=files)
    one_error_line(r, 2, "--out", "is a file, not a directory")


def test_lifetime_rows_every_zero_hours_is_a_message(files):
    r = impulso_cli("lifetime", LIFETIME, "--row-step-h", "0", cwd=files)
    one_error_line(r, 2, "--row-step-h", "more than 0")


@pytest.mark.parametrize("address", ["http://nope", "tcp://nohost", "tcp://h:99999", "nope"])
def test_a_scheduler_that_is_no_dask_address_is_a_message(files, address):
    r = impulso_cli(
        "mc",
        "thesis.yaml",
        "--dispersions",
        "d.yaml",
        "--out",
        "mc",
        "--scheduler",
        address,
        cwd=files,
    )
    one_error_line(r, 2, "--scheduler")

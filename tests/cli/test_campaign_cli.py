"""`impulso mc` end to end: the three results, the warning about invalid draws, Ctrl-C then
--resume, and bad input (exit 2, naming the entry or the option) before any work."""

from __future__ import annotations

import json

import pyarrow.parquet as pq
import pytest
import yaml

from impulso import presets

pytestmark = pytest.mark.timeout(120)

DISPERSIONS = {
    "samples": 24,
    "seed": 9,
    "vary": {
        "spacecraft.mass_kg": {"normal": {"sigma": 5}},  # wide: about 16 % of the draws are invalid
        "firings[0].start_s": {"jitter": {"sigma_s": 0.01}},
    },
    "grid": {"thrusters.thrust_N": [0.5, 1.0]},
}


@pytest.fixture
def files(tmp_path):
    scenario = tmp_path / "thesis.yaml"
    scenario.write_text(presets.text("thesis"))
    dispersions = tmp_path / "dispersions.yaml"
    dispersions.write_text(yaml.safe_dump(DISPERSIONS, sort_keys=False))
    return scenario, dispersions


def test_mc_writes_the_samples_the_summary_and_the_report(cli, files, tmp_path):
    scenario, dispersions = files
    out = tmp_path / "mc"
    r = cli(
        "mc",
        scenario,
        "--dispersions",
        dispersions,
        "--out",
        out,
        "--workers",
        "2",
        "--chunk-size",
        "10",
    )
    assert r.exit_code == 0, r.output
    assert (
        "are invalid scenarios and will be recorded as such" in r.stderr
        and "spacecraft.mass_kg" in r.stderr
    )
    assert "samples/s" in r.stdout and "attitude_error_deg" in r.stdout
    t = pq.read_table(out / "samples.parquet")
    assert t.num_rows == 48  # 2 grid points × 24 samples
    names = t.column_names
    assert names[:4] == ["sample", "thrusters.thrust_N", "spacecraft.mass_kg", "firings[0].start_s"]
    assert names[-2:] == ["status", "error"]
    for figure in (
        "attitude_error_deg",
        "delta_v_m_s",
        "impulse_N_s",
        "propellant_kg",
        "a_m",
        "e",
        "apogee_altitude_m",
        "perigee_altitude_m",
        "rate_rad_s",
    ):
        assert figure in names
    df = t.to_pandas()
    invalid = df[df.status == "invalid"]
    assert (
        len(invalid) > 0
        and invalid.error.str.contains("spacecraft.mass_kg").all()
        and invalid.a_m.isna().all()
    )
    summary = json.loads((out / "summary.json").read_text())
    assert (
        summary["samples"] == 48
        and summary["invalid"] == len(invalid)
        and summary["grid_points"] == 2
    )
    assert [p["values"] for p in summary["grid"]] == [
        {"thrusters.thrust_N": 0.5},
        {"thrusters.thrust_N": 1.0},
    ]
    assert set(summary["figures"]["delta_v_m_s"]["percentiles"]) == {
        "p1",
        "p5",
        "p25",
        "p50",
        "p75",
        "p95",
        "p99",
    }
    assert (out / "mc_report.png").read_bytes()[:4] == b"\x89PNG"

    again = cli("mc", scenario, "--dispersions", dispersions, "--out", out)
    assert again.exit_code == 2 and "--out:" in again.stderr and "--resume" in again.stderr


@pytest.mark.parametrize(
    "change, args, words",
    [
        (
            {"vary": {"spacecraft.mas_kg": {"uniform": {"low": 1, "high": 2}}}},
            [],
            "vary.spacecraft.mas_kg: spacecraft has no field 'mas_kg'",
        ),
        (
            {"vary": {"firings[0].start_s": {"normal": {"sigma": -1}}}},
            [],
            "vary.firings[0].start_s.normal.sigma: must be greater than 0",
        ),
        (
            {"vary": {"spacecraft.mass_kg": {"uniform": {"low": -2, "high": -1}}}},
            [],
            "every sample checked is an invalid scenario",
        ),
        ({}, ["--samples", "0"], "--samples: must be at least 1"),
        ({}, ["--seed", "-1"], "--seed: must be at least 0"),
        (
            {},
            ["--scheduler", "localhost:8786"],
            "--scheduler: must be a dask scheduler's address such as tcp://HOST:PORT",
        ),
        ({}, ["--resume"], "holds no campaign to resume"),
        ({}, ["--series", "3,x"], "--series: must be 'worst' or sample indices"),
        ({}, ["--series", "48"], "--series: sample 48 does not exist"),
        (
            {},
            ["--scheduler", "tcp://127.0.0.1:1", "--workers", "2"],
            "--workers: sizes the local cluster",
        ),
    ],
)
def test_bad_input_exits_2_naming_the_entry(cli, files, tmp_path, change, args, words):
    scenario, dispersions = files
    data = {**DISPERSIONS, **change}
    if "vary" in change:
        data.pop("grid")
    dispersions.write_text(yaml.safe_dump(data, sort_keys=False))
    r = cli("mc", scenario, "--dispersions", dispersions, "--out", tmp_path / "bad", *args)
    assert r.exit_code == 2, r.output
    assert words in r.stderr
    assert "Traceback" not in r.output


def test_a_missing_dispersions_file_is_named(cli, files, tmp_path):
    scenario, _ = files
    r = cli("mc", scenario, "--dispersions", tmp_path / "nope.yaml", "--out", tmp_path / "o")
    assert r.exit_code == 2 and "--dispersions:" in r.stderr and "no such file" in r.stderr


def test_ctrl_c_keeps_the_saved_chunks_and_resume_finishes_the_rest(cli, files, tmp_path):
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    scenario, dispersions = files
    dispersions.write_text(
        yaml.safe_dump({"seed": 3, "vary": {"firings[0].start_s": {"jitter": {"sigma_s": 0.01}}}})
    )
    out = tmp_path / "mc"
    args = [
        "mc",
        str(scenario),
        "--dispersions",
        str(dispersions),
        "--samples",
        "1200",
        "--out",
        str(out),
        "--workers",
        "1",
        "--chunk-size",
        "20",
        "--no-report",
    ]
    p = subprocess.Popen(
        [str(Path(sys.executable).with_name("impulso")), *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 60
        while (
            len(list((out / "chunks").glob("*.parquet"))) < 2
            and time.monotonic() < deadline
            and p.poll() is None
        ):
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)
        _, stderr = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    saved = len(list((out / "chunks").glob("*.parquet")))
    assert p.returncode == 1, stderr
    assert "interrupted" in stderr and "--resume" in stderr and "Traceback" not in stderr
    assert 2 <= saved < 60 and not (out / "samples.parquet").exists()
    r = cli(*args[:-5], "--workers", "2", "--resume", "--no-report")
    assert r.exit_code == 0, r.output
    assert f"resumed: {saved} of 60 chunks were saved already" in r.stdout
    assert pq.read_table(out / "samples.parquet").column("sample").to_pylist() == list(range(1200))
    # All saved: a second resume runs nothing and rewrites the same results; --series adds the
    # full runs of the samples asked for, whose final state is their row's.
    again = cli(*args[:-5], "--workers", "1", "--resume", "--no-report", "--series", "7,1199")
    assert again.exit_code == 0 and "resumed: 60 of 60 chunks were saved already" in again.stdout
    rows = pq.read_table(out / "samples.parquet").to_pandas().set_index("sample")
    for k in (7, 1199):
        final = json.loads((out / "series" / f"sample-{k}" / "summary.json").read_text())["final"]
        assert final["a_m"] == pytest.approx(rows.loc[k, "a_m"], rel=1e-12)
        assert final["yaw_deg"] == pytest.approx(rows.loc[k, "yaw_deg"], rel=1e-9)
        assert (out / "series" / f"sample-{k}" / "timeseries.parquet").is_file()


def test_sample_k_prints_its_realised_scenario_to_rerun(cli, files, tmp_path):
    from impulso.campaign import build_plan, load_dispersions
    from impulso.scenario import Scenario

    scenario, dispersions = files
    r = cli("mc", scenario, "--dispersions", dispersions, "--sample", "27")
    assert r.exit_code == 0, r.output
    printed = Scenario.from_yaml(r.stdout)
    _, expected = build_plan(presets.get("thesis"), load_dispersions(dispersions)).scenario_of(27)
    assert printed.name == "thesis-sample-27"
    assert (
        printed.model_copy(update={"name": expected.name}) == expected
    )  # every realised number, exactly
    bad = cli("mc", scenario, "--dispersions", dispersions, "--sample", "48")
    assert bad.exit_code == 2 and "--sample: must be from 0 to 47" in bad.stderr
    no_out = cli("mc", scenario, "--dispersions", dispersions)
    assert no_out.exit_code == 2 and "--out:" in no_out.stderr

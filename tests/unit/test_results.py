"""Result: the columns of docs/scenario.md, summary.json's content, files, and thread safety."""

from __future__ import annotations

import json
import math
import threading

import numpy as np
import pyarrow.parquet as pq
import pytest

import impulso
from impulso import COLUMNS, presets


def test_timeseries_has_exactly_the_design_columns(preset_result):
    t = preset_result("thesis").timeseries
    assert t.column_names == list(COLUMNS)
    assert str(t.schema.field("thrusters_on").type) == "uint64"
    assert all(str(t.schema.field(c).type) == "double" for c in COLUMNS if c != "thrusters_on")


def test_thrusters_on_bits(preset_result):
    c = preset_result("thesis-opposite").columns
    t, on = c["t_s"], c["thrusters_on"]
    assert set(on[(t > 2.0) & (t < 2.05)]) == {(1 << 0) | (1 << 5)}  # thrusters 1 and 6
    assert set(on[(t > 3.0) & (t < 3.05)]) == {(1 << 1) | (1 << 4)}  # thrusters 2 and 5
    assert set(on[t > 3.1]) == {0}


def test_summary_content(preset_result):
    r = preset_result("thesis")
    s = r.summary
    f = s["final"]
    for key in (
        "a_m",
        "e",
        "i_deg",
        "roll_deg",
        "pitch_deg",
        "yaw_deg",
        "raan_deg",
        "argp_deg",
        "nu_deg",
        "apogee_altitude_m",
        "perigee_altitude_m",
        "period_s",
        "speed_m_s",
    ):
        assert isinstance(f[key], float), key
    assert f["t_s"] == 10.0 and f["a_m"] == r.columns["a_m"][-1]
    # Gross: 1 N on 5 kg for 0.05 s. Net: the force turns with the cube, whose angle grows as
    # θ(t) = θf (t/T)², θf = |ω(T)| T/2 with |ω(T)| = 0.3 √2 rad/s: |mean of e^(iθ)| times the gross.
    assert s["delta_v_gross_m_s"] == pytest.approx(0.01, rel=1e-9)
    u = np.linspace(0.0, 1.0, 200_001)
    theta = 0.3 * math.sqrt(2) * 0.05 / 2 * u**2
    turned = math.hypot(np.trapezoid(np.cos(theta), u), np.trapezoid(np.sin(theta), u))
    assert s["delta_v_m_s"] == pytest.approx(0.01 * turned, rel=1e-9)
    assert 1 - turned > 4e-6  # the net is not the gross
    assert s["impulse_N_s"] == pytest.approx(0.05, rel=1e-9) and s["propellant_kg"] == 0.0
    assert s["analytic"]["delta_a_m"] == pytest.approx(20.076, abs=1e-3)
    assert abs(s["analytic"]["chi_deg"]) < 0.5
    assert set(s["solver"]) == {"method", "steps", "rejected", "evaluations", "wall_time_s"}
    assert s["scenario"] == presets.get("thesis").to_dict()
    p = s["provenance"]
    assert len(p["scenario_sha256"]) == 64 and p["impulso_version"] and p["core_version"]
    json.dumps(s, allow_nan=False)


def test_summary_of_an_escape_has_no_nan(tmp_path):
    s = presets.get("thesis").model_copy(update={"name": "escape"})
    s = impulso.Scenario.from_dict(
        # 1+2 push along +x without torque at 100 m/s² (the bound) for 40 s: Δv 4 km/s, beyond
        # the 3.05 km/s escape needs at 1000 km.
        {
            **s.to_dict(),
            "duration_s": 60.0,
            "output_step_s": 0.1,
            "thrusters": {"layout": "cube8", "thrust_N": 250.0},
            "firings": [
                {"thruster": 1, "start_s": 0.0, "end_s": 40.0},
                {"thruster": 2, "start_s": 0.0, "end_s": 40.0},
            ],
        }
    )
    r = impulso.simulate(s)
    f = r.summary["final"]
    assert (
        f["orbit_kind"] == "hyperbolic" and f["period_s"] is None and f["apogee_altitude_m"] is None
    )
    assert r.summary["analytic"]["escape"] is True
    r.save(tmp_path, report=False)
    json.loads((tmp_path / "summary.json").read_text())


def test_save_writes_every_file(tmp_path, preset_result):
    r = preset_result("thesis-single")
    paths = r.save(tmp_path / "out", csv=True)
    assert {p.name for p in paths.values()} == {
        "timeseries.parquet",
        "timeseries.csv",
        "summary.json",
        "report.png",
    }
    table = pq.read_table(paths["timeseries"])
    assert table.column_names == list(COLUMNS) and table.num_rows == len(r)
    header = paths["csv"].read_text().splitlines()[0]
    assert header.replace('"', "").split(",") == list(COLUMNS)
    assert paths["report"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert json.loads(paths["summary"].read_text())["name"] == "thesis-single"


def test_simulate_accepts_dicts_text_and_paths(tmp_path):
    s = presets.get("thesis")
    p = tmp_path / "s.yaml"
    p.write_text(s.to_yaml())
    a = impulso.simulate(s.to_dict()).columns["a_m"][-1]
    assert impulso.simulate(str(p)).columns["a_m"][-1] == a
    assert impulso.simulate(p).columns["a_m"][-1] == a
    assert impulso.simulate(s.to_yaml()).columns["a_m"][-1] == a


def test_simulate_from_threads_is_safe_and_deterministic():
    names = ["thesis", "thesis-single", "thesis-opposite", "thesis-collinear"] * 2
    out: dict[int, float] = {}

    def work(k: int) -> None:
        out[k] = float(impulso.simulate(presets.get(names[k])).summary["final"]["a_m"])

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(names))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(out) == len(names)
    for k in range(4):
        assert out[k] == out[k + 4]


def test_progress_and_cancel():
    seen: list[float] = []
    impulso.simulate(presets.get("cubesat-3u"), progress=seen.append)
    assert seen and min(seen) >= 0 and max(seen) <= 1 and seen == sorted(seen)
    token = impulso.CancelToken()
    token.cancel()
    with pytest.raises(impulso.CancelledError):
        impulso.simulate(presets.get("cubesat-3u"), cancel=token)


def test_in_plane_impulse_angle():
    from impulso.results.result import in_plane_impulse

    r0, v0 = np.array([7e6, 0, 0]), np.array([0, 7.5e3, 0])
    mag, out, chi = in_plane_impulse(r0, v0, np.array([0.01, 0.01, 0.002]))
    assert mag == pytest.approx(math.sqrt(2) * 0.01) and out == pytest.approx(0.002)
    assert chi == pytest.approx(math.pi / 4)  # half-way between along-track and outward


def test_simulate_many_keeps_order_and_reports_failures():
    ok = presets.get("thesis-collinear")
    down = ok.to_dict() | {
        "duration_s": 4000.0,
        "output_step_s": 10.0,
        "thrusters": {
            "layout": "cube8",
            "thrust_N": 250.0,
        },  # 5 + 6 at 100 m/s² for 4 s: 400 m/s retrograde
        "firings": [
            {"thruster": 5, "start_s": 0.0, "end_s": 4.0},
            {"thruster": 6, "start_s": 0.0, "end_s": 4.0},
        ],
    }
    out = impulso.simulate_many([ok, down, presets.get("thesis")], return_exceptions=True)
    assert out[0].scenario.name == "thesis-collinear" and out[2].scenario.name == "thesis"
    assert isinstance(out[1], impulso.ReentryError) and out[1].t > 0
    with pytest.raises(impulso.ReentryError):
        impulso.simulate_many([ok, down])


def test_save_is_all_or_nothing(tmp_path, monkeypatch):
    """A failure while saving (here the figure) leaves neither new files nor temporary ones."""
    import impulso
    import impulso.results.plots

    res = impulso.simulate(impulso.presets.get("thesis"))

    def broken(result, path):
        raise RuntimeError("cannot draw")

    monkeypatch.setattr(impulso.results.plots, "render_report", broken)
    with pytest.raises(RuntimeError, match="cannot draw"):
        res.save(tmp_path, csv=True)
    assert list(tmp_path.iterdir()) == []
    paths = res.save(tmp_path / "ok", csv=True, report=False)
    assert sorted(p.name for p in (tmp_path / "ok").iterdir()) == [
        "summary.json",
        "timeseries.csv",
        "timeseries.parquet",
    ]
    assert set(paths) == {"timeseries", "summary", "csv"}


def test_a_result_displays_in_a_notebook_as_the_cli_summary():
    from html.parser import HTMLParser

    from impulso.cli.run import summary_table
    from impulso.results.summary_rows import summary_rows

    res = impulso.simulate(impulso.presets.get("thesis"))
    html = res._repr_html_()

    class Cells(HTMLParser):
        def __init__(self):
            super().__init__()
            self.cells, self.inside = [], False

        def handle_starttag(self, tag, attrs):
            self.inside = tag == "td"

        def handle_data(self, data):
            if self.inside:
                self.cells.append(data)
                self.inside = False

    p = Cells()
    p.feed(html)
    rows = summary_rows(res)
    assert p.cells == [x for row in rows for x in row]
    cli = summary_table(res)
    assert list(cli.columns[0]._cells) == [k for k, _ in rows]
    assert "semi-major axis" in html and "thesis" in html

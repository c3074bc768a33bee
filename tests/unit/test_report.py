"""report.png draws user text as plain text, and never leaves a half-written image."""

from __future__ import annotations

import json

import pytest
import yaml

import impulso
from impulso import presets
from impulso.results.plots import render_comparison, render_report

MATHTEXT = r"bad $\frac{$ name"  # unbalanced mathtext: matplotlib's parser raises on it


@pytest.fixture(scope="module")
def result():
    return impulso.simulate(presets.get("thesis").model_copy(update={"name": MATHTEXT}))


def test_a_name_with_mathtext_is_drawn_as_plain_text(result, tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    titles = []
    original = Figure.suptitle
    monkeypatch.setattr(
        Figure, "suptitle", lambda self, t, **kw: titles.append(t) or original(self, t, **kw)
    )
    out = render_report(result, tmp_path / "report.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert titles and titles[0].startswith(MATHTEXT)


def test_comparison_with_mathtext_name(tmp_path):
    c = impulso.compare(
        presets.get("thesis-single").model_copy(update={"name": MATHTEXT}), "thesis_linear"
    )
    assert render_comparison(c, tmp_path / "compare.png").read_bytes()[:4] == b"\x89PNG"


def test_cli_writes_every_file_for_a_mathtext_name(cli, tmp_path):
    data = presets.get("thesis").to_dict() | {"name": MATHTEXT}
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(data))
    r = cli("run", p, "--out", tmp_path / "out")
    assert r.exit_code == 0, r.output
    assert {f.name for f in (tmp_path / "out").iterdir()} == {
        "timeseries.parquet",
        "summary.json",
        "report.png",
    }


def test_a_failed_render_leaves_no_file(result, tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    def fail(self, fname, *a, **kw):  # writes part of the image, then fails
        if hasattr(fname, "write"):
            fname.write(b"\x89PNG half")
        else:
            with open(fname, "wb") as f:
                f.write(b"\x89PNG half")
        raise OSError("disk full")

    target = tmp_path / "report.png"
    target.write_bytes(b"the previous report")
    monkeypatch.setattr(Figure, "savefig", fail)
    with pytest.raises(OSError):
        render_report(result, target)
    assert target.read_bytes() == b"the previous report"
    assert [f.name for f in tmp_path.iterdir()] == ["report.png"]  # no temporary file left


CONTROL_PANELS = {"commanded torque\n(mN·m)", "attitude error\n(deg, log)", "valve on-time (s)"}


@pytest.mark.parametrize("preset, controlled", [("cubesat-3u-control", True), ("thesis", False)])
def test_control_panels_appear_exactly_when_the_run_is_controlled(
    cli, tmp_path, monkeypatch, preset, controlled
):
    import impulso.results.plots as report

    drawn = []
    save = report._save
    monkeypatch.setattr(report, "_save", lambda fig, path: drawn.append(fig) or save(fig, path))
    r = cli("run", "-", "--out", tmp_path, input=cli("new", "--preset", preset).stdout)
    assert r.exit_code == 0, r.output
    (fig,) = drawn
    axes = {a.get_ylabel(): a for a in fig.axes}
    if not controlled:
        assert not CONTROL_PANELS & set(axes) and len(fig.axes) == 4
        return
    assert set(axes) >= CONTROL_PANELS and len(fig.axes) == 7
    assert axes["attitude error\n(deg, log)"].get_yscale() == "log"
    # Each mode's start is marked and named: detumble, hold, slew.
    torque = axes["commanded torque\n(mN·m)"]
    assert [t.get_text() for t in torque.texts] == ["detumble", "hold", "slew"]
    assert sorted(line.get_xdata()[0] for line in torque.lines if line.get_linestyle() == "-.") == [
        0.0,
        60.0,
        150.0,
    ]
    # The bars are summary.json's on-times, labelled with its pulse counts.
    summary = json.loads((tmp_path / "summary.json").read_text())["control"]
    valves = axes["valve on-time (s)"]
    assert [b.get_height() for b in valves.patches] == pytest.approx(
        list(summary["on_time_s"].values())
    )
    assert [t.get_text() for t in valves.texts] == [
        f"{n} pulses" for n in summary["pulses"].values()
    ]


def test_spans_merge_into_what_the_page_shows():
    from impulso.results.plots import merged_spans

    assert merged_spans([(3, 4), (0, 1), (0.5, 2)], 0.0) == [(0, 2), (3, 4)]
    assert merged_spans([(0, 1), (1.0005, 2)], 0.001) == [(0, 2)]  # a gap under a pixel closes
    assert merged_spans([(0, 1), (1.01, 2)], 0.001) == [(0, 1), (1.01, 2)]
    assert merged_spans([], 1.0) == []


def test_ten_thousand_firings_shade_each_panel_with_one_artist(monkeypatch, tmp_path):
    """A run of 10,000 firings drew 40,000 patches (one axvspan a firing and panel): 105 s for
    report.png. The firings of a panel are one collection of merged spans now."""
    from matplotlib.collections import PolyCollection

    import impulso.results.plots as report

    d = presets.get("thesis").to_dict()
    d.update(
        duration_s=2000.0,
        output_step_s=1.0,
        firings=[
            {"thruster": 1 + k % 8, "start_s": 0.1 + 0.2 * k, "end_s": 0.15 + 0.2 * k}
            for k in range(10000)
        ],
    )
    r = impulso.simulate(impulso.Scenario.from_dict(d))
    axes = []
    monkeypatch.setattr(report, "_save", lambda fig, path: axes.extend(fig.axes) or path)
    report.render_report(r, tmp_path / "report.png")
    assert axes
    for ax in axes:
        shades = [c for c in ax.collections if isinstance(c, PolyCollection)]
        assert len(shades) == 1 and len(ax.patches) == 0, (len(shades), len(ax.patches))
        # 0.05 s on, 0.15 s off over 2000 s: each gap is under the merge resolution (1/4000 of
        # the axis, 0.5 s; about a third of a pixel of 1,100), so the shading is one span.
        assert len(shades[0].get_paths()) == 1

"""report.png draws user text as plain text, and never leaves a half-written image."""

from __future__ import annotations

import pytest
import yaml

import impulso
from impulso import presets
from impulso.report import render_comparison, render_report

MATHTEXT = r"bad $\frac{$ name"  # unbalanced mathtext: matplotlib's parser raises on it


@pytest.fixture(scope="module")
def result():
    return impulso.simulate(presets.get("thesis").model_copy(update={"name": MATHTEXT}))


def test_a_name_with_mathtext_is_drawn_as_plain_text(result, tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    titles = []
    original = Figure.suptitle
    monkeypatch.setattr(Figure, "suptitle", lambda self, t, **kw: titles.append(t) or original(self, t, **kw))
    out = render_report(result, tmp_path / "report.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert titles and titles[0].startswith(MATHTEXT)


def test_comparison_with_mathtext_name(tmp_path):
    c = impulso.compare(presets.get("thesis-single").model_copy(update={"name": MATHTEXT}), "thesis_linear")
    assert render_comparison(c, tmp_path / "compare.png").read_bytes()[:4] == b"\x89PNG"


def test_cli_writes_every_file_for_a_mathtext_name(cli, tmp_path):
    data = presets.get("thesis").to_dict() | {"name": MATHTEXT}
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(data))
    r = cli("run", p, "--out", tmp_path / "out")
    assert r.exit_code == 0, r.output
    assert {f.name for f in (tmp_path / "out").iterdir()} == {"timeseries.parquet", "summary.json", "report.png"}


def test_a_failed_render_leaves_no_file(result, tmp_path, monkeypatch):
    from matplotlib.figure import Figure

    def fail(self, fname, *a, **kw):  # writes part of the image, then fails
        if hasattr(fname, "write"):
            fname.write(b"\x89PNG half")
        else:
            open(fname, "wb").write(b"\x89PNG half")
        raise OSError("disk full")

    target = tmp_path / "report.png"
    target.write_bytes(b"the previous report")
    monkeypatch.setattr(Figure, "savefig", fail)
    with pytest.raises(OSError):
        render_report(result, target)
    assert target.read_bytes() == b"the previous report"
    assert [f.name for f in tmp_path.iterdir()] == ["report.png"]  # no temporary file left

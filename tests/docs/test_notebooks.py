"""The notebooks of examples/ run top to bottom in a fresh kernel, and a Result and a Comparison
display as HTML tables in one (nbclient, headless)."""

from __future__ import annotations

import functools

import pytest

pytest.importorskip(
    "nbclient", reason="the docs extra is not installed: pip install 'impulso[docs]'"
)
pytest.importorskip(
    "ipykernel", reason="the docs extra is not installed: pip install 'impulso[docs]'"
)

from execute_notebooks import NOTEBOOKS, execute


@functools.cache
def _executed(path):
    return execute(path, timeout_s=240)


def test_there_are_the_five_notebooks():
    assert {p.stem for p in NOTEBOOKS} >= {
        "thesis_chapter5",
        "burn_and_orbit",
        "attitude_models",
        "detumble",
        "campaign",
        "lifetime",
    }


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_the_notebook_runs(path):
    nb = _executed(path)
    errors = [
        o
        for c in nb.cells
        if c.cell_type == "code"
        for o in c.get("outputs", [])
        if o.output_type == "error"
    ]
    assert not errors


def test_the_thesis_notebook_prints_the_thesiss_numbers():
    nb = _executed(next(p for p in NOTEBOOKS if p.stem == "thesis_chapter5"))
    text = "".join(
        o.get("text", "")
        for c in nb.cells
        if c.cell_type == "code"
        for o in c.outputs
        if o.output_type == "stream"
    )
    for expected in (
        "V0 = 7350.1386 m/s",
        "T = 6307.119 s",
        "Δa = 20.076 m",
        "e = 2.721e-06",
        "apogee 1000.0402 km",
    ):
        assert expected in text, expected


def test_a_result_and_a_comparison_display_as_tables_in_a_kernel():
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_code_cell(
            "import impulso\nimpulso.simulate(impulso.presets.get('thesis'))"
        ),
        nbformat.v4.new_code_cell(
            "impulso.compare(impulso.presets.get('thesis-single'), 'thesis_linear')"
        ),
        nbformat.v4.new_code_cell(
            "%matplotlib inline\nimpulso.simulate(impulso.presets.get('thesis')).plot('rates')"
        ),
    ]
    NotebookClient(nb, timeout=120, kernel_name="python3").execute()
    result_html = nb.cells[0].outputs[0]["data"]["text/html"]
    assert (
        result_html.startswith("<table>")
        and "semi-major axis" in result_html
        and "20.076 m" in result_html
    )
    compare_html = nb.cells[1].outputs[0]["data"]["text/html"]
    assert (
        "thesis_linear − nonlinear" in compare_html
        and "roll" in compare_html
        and "2.6 deg" in compare_html
    )
    assert "image/png" in nb.cells[2].outputs[0]["data"]

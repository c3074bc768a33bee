"""The documentation site (mkdocs.yml): it builds with warnings as errors, works offline, and its
generated pages list what their sources hold (the schema's fields, the CLI's options, the API's
endpoints, the presets, the notebooks)."""

from __future__ import annotations

import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
pytest.importorskip("mkdocs", reason="the docs extra is not installed: pip install 'impulso[docs]'")


def _generate():
    spec = importlib.util.spec_from_file_location(
        "impulso_docs_generate_test", ROOT / "docs/reference/generate.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """The built site: `make test` builds it first (`make docs`) and names it in IMPULSO_SITE;
    run alone, this builds it, strict, into a temporary directory."""
    given = os.environ.get("IMPULSO_SITE")
    if given:
        path = Path(given)
        assert (path / "index.html").is_file(), (
            f"IMPULSO_SITE={given} has no index.html: run make docs"
        )
        return path
    out = tmp_path_factory.mktemp("site")
    mkdocs = shutil.which("mkdocs", path=str(Path(sys.executable).parent)) or "mkdocs"
    r = subprocess.run(
        [mkdocs, "build", "--strict", "--quiet", "-d", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env={**os.environ, "NO_MKDOCS_2_WARNING": "1"},
        timeout=600,
    )
    assert r.returncode == 0, r.stderr[-4000:]
    return out


def _html(site: Path) -> dict[Path, str]:
    return {p: p.read_text(encoding="utf-8") for p in site.rglob("*.html")}


# A reference the browser loads by itself: a script, a stylesheet, a font, an icon, a preconnect.
_LOADED = re.compile(
    r"<(script|link|img|iframe|source)\b[^>]*?\b(src|href)\s*=\s*[\"']?(https?:)?//", re.I
)
_CSS_URL = re.compile(r"(@import|url\()\s*[\"']?(https?:)?//", re.I)


def test_the_site_loads_nothing_from_the_network(site):
    pages = _html(site)
    assert len(pages) > 30
    for path, text in pages.items():
        m = _LOADED.search(text)
        assert m is None, f"{path.relative_to(site)} loads {text[m.start() : m.start() + 160]!r}"
        m = _CSS_URL.search(text)
        assert m is None, f"{path.relative_to(site)}: {text[m.start() : m.start() + 120]!r}"
        assert "fonts.googleapis" not in text and "fonts.gstatic" not in text, path
    for css in site.rglob("*.css"):
        m = _CSS_URL.search(css.read_text(encoding="utf-8"))
        assert m is None, f"{css.relative_to(site)} imports from the network"


def test_the_offline_check_catches_a_cdn_script():
    """The patterns above are not vacuous: they match the references a CDN would add."""
    assert _LOADED.search(
        '<script src="https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-mml-chtml.js"></script>'
    )
    assert _LOADED.search("<link rel=stylesheet href=//fonts.googleapis.com/css?family=Roboto>")
    assert _CSS_URL.search("@import url('https://fonts.googleapis.com/css2?family=Roboto');")
    assert not _LOADED.search('<a href="https://squidfunk.github.io/mkdocs-material/">Material</a>')


def _schema_models(schema: dict) -> dict[str, list[str]]:
    models = {"Scenario": list(schema["properties"])}
    for name, d in schema["$defs"].items():
        if d.get("properties"):
            models[name] = list(d["properties"])
    return models


def test_the_scenario_page_lists_every_field_of_the_schema(site):
    schema = json.loads((ROOT / "schema/scenario.schema.json").read_text(encoding="utf-8"))
    text = (site / "reference/scenario/index.html").read_text(encoding="utf-8")
    # Each model's section: from its heading to the next; its rows' first cells are the fields.
    sections = re.split(r"<h2 id=\"", text)[1:]
    found = {}
    for sec in sections:
        name = re.search(r">([^<]+)<a class=\"headerlink\"", sec) or re.search(
            r">([^<]+)</h2>", sec
        )
        fields = re.findall(r"<tr>\s*<td><code>([^<]+)</code></td>", sec)
        found[name.group(1).strip()] = fields
    expected = _schema_models(schema)
    assert set(found) == set(expected)
    for model, fields in expected.items():
        assert found[model] == fields, model


def test_the_scenario_page_gives_each_fields_unit_default_and_rule():
    page = _generate().scenario_page()
    row = next(line for line in page.splitlines() if line.startswith("| `duration_s` |"))
    assert row.split(" | ")[2:5] == [
        "s",
        "`10.0`",
        "≥ 0.001; ≤ 2.592e+06; Simulated time, s, from 0.001 to 30 days. |",
    ]
    row = next(line for line in page.splitlines() if line.startswith("| `altitude_km` |"))
    assert row.split(" | ")[2] == "km"


def test_the_cli_page_lists_every_command_and_option(site):
    import typer

    from impulso.cli import app

    text = (site / "reference/cli/index.html").read_text(encoding="utf-8")
    root = typer.main.get_command(app)
    for name, cmd in root.commands.items():
        assert f"<code>impulso {name}</code>" in text, name
        for p in cmd.params:
            for opt in getattr(p, "opts", []) if p.param_type_name == "option" else []:
                assert f"<code>{opt}</code>" in text, (name, opt)
    assert "--install-completion" in text


def test_the_http_page_lists_every_endpoint(site):
    openapi = json.loads((ROOT / "schema/openapi.json").read_text(encoding="utf-8"))
    text = (site / "reference/http/index.html").read_text(encoding="utf-8")
    for path, ops in openapi["paths"].items():
        for method in ops:
            assert f"<code>{method.upper()} {path}</code>" in text, (method, path)


def test_a_page_per_preset_and_per_notebook(site):
    from impulso import presets

    for name in presets.names():
        page = (site / f"presets/{name}/index.html").read_text(encoding="utf-8")
        assert presets.title(name).split(",")[0].replace("&", "&amp;") in page, name
    for nb in (ROOT / "examples").glob("*.ipynb"):
        assert (site / "examples" / nb.stem / "index.html").is_file(), nb.name
    api = (site / "reference/python/index.html").read_text(encoding="utf-8")
    for name in (
        "simulate.simulate",
        "simulate.compare",
        "results.Result.plot",
        "results.Result.to_polars",
        "results.Result.to_xarray",
        "results.Comparison",
        "scenario.models.Scenario.from_dict",
        "presets.get",
    ):
        assert f'id="impulso.{name}"' in api, name


def test_links_out_of_docs_point_at_the_sites_own_pages(site):
    """docs/models.md links ../benches/README.md for GitHub; the site has that as a page."""
    text = (site / "models/index.html").read_text(encoding="utf-8")
    assert 'href="../benchmarks/"' in text
    assert (site / "benchmarks/index.html").is_file()

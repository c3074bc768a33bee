"""docs/layouts/ is what `make layouts` writes: a stale page fails here, as a stale schema fails
`make schema-check`."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from impulso import presets

DOCS = Path(__file__).parents[2] / "docs" / "layouts"
# The pages' generator is docs tooling (docs/layouts/generate.py), not part of the package.
_spec = importlib.util.spec_from_file_location("impulso_docs_layouts", DOCS / "generate.py")
_generate = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_generate)
main = _generate.main


def test_committed_layout_pages_are_up_to_date(capsys):
    assert main(["--check", str(DOCS)]) == 0, capsys.readouterr().err


def test_every_preset_and_cube8_has_a_page():
    assert {p.stem for p in DOCS.glob("*.md")} == set(presets.names()) | {"cube8"}


def test_a_stale_page_is_caught(tmp_path, capsys):
    for p in DOCS.iterdir():
        (tmp_path / p.name).write_bytes(p.read_bytes())
    page = tmp_path / "cube8.md"
    page.write_text(page.read_text().replace("2bF", "3bF", 1))
    assert main(["--check", str(tmp_path)]) == 1
    assert "cube8.md" in capsys.readouterr().err

"""mkdocs hooks (mkdocs.yml `hooks:`): the generated pages, the notebooks, repository links.

- `on_files` adds the pages of docs/reference/generate.py (scenario, command line, HTTP API,
  a page per preset, benchmarks; the first four replace their placeholders in docs/) and the notebooks of examples/ (rendered by mkdocs-jupyter
  from their stored outputs: `make notebooks` refreshes them), before mkdocs-jupyter looks.
- `on_page_markdown` rewrites links that leave docs/ for a file the site also has
  (`../benches/README.md` -> the benchmarks page), so the pages read on GitHub and here alike.
"""

from __future__ import annotations

import importlib.util
import posixpath
import re
import sys
from pathlib import Path

from mkdocs.plugins import event_priority
from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location(
    "impulso_docs_generate", Path(__file__).with_name("generate.py")
)
generate = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = generate
_spec.loader.exec_module(generate)

# Repository files outside docs/ that the site shows as a page of its own.
REPO_PAGES = {
    "benches/README.md": "benchmarks.md",
    "README.md": "index.md",
    "schema/scenario.schema.json": "reference/scenario.md",
    "schema/openapi.json": "reference/http.md",
}
_LINK = re.compile(r"\]\(([^)\s#]+)(#[^)\s]*)?\)")


def _pages() -> dict[str, str]:
    pages = {
        "reference/scenario.md": generate.scenario_page(),
        "reference/cli.md": generate.cli_page(),
        "reference/http.md": generate.http_page(),
        "benchmarks.md": generate.benchmarks_page(),
    }
    pages.update({f"presets/{n}.md": generate.preset_page(n) for n in generate.preset_names()})
    return pages


@event_priority(100)  # before mkdocs-jupyter's on_files, which takes the notebooks over
def on_files(files, config):
    for uri, text in _pages().items():
        stub = files.get_file_from_path(uri)  # a placeholder in docs/ that says it is generated
        if stub is not None:
            files.remove(stub)
        files.append(File.generated(config, uri, content=text))
    for nb in sorted((ROOT / "examples").glob("*.ipynb")):
        uri = f"examples/{nb.name}"
        files.append(
            File(
                uri,
                src_dir=str(ROOT),
                dest_dir=config["site_dir"],
                use_directory_urls=config["use_directory_urls"],
            )
        )
    return files


def on_page_markdown(markdown, page, config, files):
    """Links into the repository outside docs/ become links to the page the site has for them."""
    src = page.file.src_uri
    real = {"benchmarks.md": "benches/README.md"}.get(src, f"docs/{src}")
    here = posixpath.dirname(real)

    def fix(m: re.Match) -> str:
        target, anchor = m.group(1), m.group(2) or ""
        if "://" in target or target.startswith(("mailto:", "/")):
            return m.group(0)
        repo_path = posixpath.normpath(posixpath.join(here, target))
        if repo_path.startswith("docs/"):
            site_target = repo_path[len("docs/") :]
        elif repo_path in REPO_PAGES:
            site_target = REPO_PAGES[repo_path]
        else:
            return m.group(0)
        rel = posixpath.relpath(site_target, posixpath.dirname(src) or ".")
        return f"]({rel}{anchor})"

    return _LINK.sub(fix, markdown)

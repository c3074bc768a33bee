"""Run the notebooks of examples/ in a fresh kernel (nbclient): the tests call `execute`, and
`make notebooks` (`python tests/docs/execute_notebooks.py --write`) stores their outputs in the
files, which the site shows (mkdocs.yml: mkdocs-jupyter does not execute them at build time)."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "examples").glob("*.ipynb"))
TIMEOUT_S = 240  # per cell; the campaign's 50 samples on one worker take a few seconds


def execute(path: Path, timeout_s: int = TIMEOUT_S):
    """The executed notebook (nbformat node); a failing cell raises nbclient's CellExecutionError."""
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    # Matplotlib's inline figures at a modest resolution keep the stored outputs small.
    client = NotebookClient(
        nb,
        timeout=timeout_s,
        kernel_name="python3",
        resources={"metadata": {"path": str(path.parent)}},
    )
    client.execute()
    return nb


def main(argv: list[str]) -> int:
    import nbformat

    write = "--write" in argv
    for path in NOTEBOOKS:
        nb = execute(path)
        for cell in nb.cells:
            cell.get("metadata", {}).pop("execution", None)
        if write:
            nbformat.write(nb, path)
        print(f"{path.relative_to(ROOT)}: ran{' and stored' if write else ''}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

"""The repository stands alone: no file cites a document that is not in it.

Code and docs once cited the project's shared notes (a physics note, a design note, a style
note) and the thesis as "seed §5.2" or by its path: none of those is in the repository. A
citation must name a file of the repository (docs/models.md, ...) or the thesis by its title
and section ("thesis section 5.2"; the title is in README.md and at the top of each doc).
This test greps every tracked text file and names each offending file:line.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).parents[2]
SELF = Path(__file__).resolve().relative_to(ROOT).as_posix()
SKIP = ("package-lock.json",)
# A Markdown file named by its name or path: it must be one of the repository's.
MD = re.compile(r"(?<![\w/.-])([\w./-]*[A-Za-z0-9_-]\.md)\b")
# The thesis cited through the file it was handed over as ("seed §5.2", "seed chapter 5",
# "seed/000_....txt", "seed Figures 33-41"), not by its title.
SEED = re.compile(r"\bseed\s*(§|chapter\b|section\b|fig|eq|table\b)|\bseed/", re.IGNORECASE)


def tracked() -> list[str]:
    """The repository's files: tracked, and new ones git does not ignore."""
    cmd = ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"]
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, check=True).stdout
    return sorted({p for p in out.split("\0") if p})


def test_no_file_cites_a_document_outside_the_repository():
    files = tracked()
    names = {Path(p).name for p in files}
    bad = []
    for rel in files:
        if rel == SELF or rel.endswith(SKIP):
            continue
        try:
            text = (ROOT / rel).read_text(encoding="utf-8")
        except (UnicodeDecodeError, FileNotFoundError, IsADirectoryError):
            continue  # binary, or deleted in the working tree
        for n, line in enumerate(text.splitlines(), 1):
            missing = [
                m for m in MD.findall(line) if Path(m).name not in names and "://" not in line
            ]
            if missing or SEED.search(line):
                bad.append(f"{rel}:{n}: {line.strip()[:120]}")
    assert not bad, (
        f"{len(bad)} citations of documents the repository does not have:\n" + "\n".join(bad)
    )


def test_the_check_finds_what_it_looks_for():
    # The patterns themselves, so that a regex slip cannot make the test above pass vacuously.
    design = "DESIGN" + ".md"
    assert MD.findall(f"see {design}, section Results") == [design]
    assert MD.findall("see docs/models.md and README.md") == ["docs/models.md", "README.md"]
    for text in (
        "seed §5.2",
        "(seed chapter 5)",
        "Seed §4.5.1",
        "in seed/000_65efb784504e90bd.txt",
        "seed Figures 33",
    ):
        assert SEED.search(text), text
    for text in ("thesis section 5.2", "a random seed", "seed=3", "seeds explicit"):
        assert not SEED.search(text), text

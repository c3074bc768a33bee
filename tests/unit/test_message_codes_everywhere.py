"""Every rule of the scenario and of a campaign's dispersions carries a message code, and the web
app words every code in Spanish (issue 17, item 2: messages without a code stayed English in the
Spanish page, with raw field names)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SOURCES = sorted((ROOT / "python/impulso/scenario").glob("*.py"))
SOURCES += [
    ROOT / f"python/impulso/campaign/{name}.py"
    for name in ("dispersions", "paths", "sampling", "runner")
]
SOURCES.append(
    ROOT / "python/impulso/results/run_warnings.py"
)  # the run's own warnings, in summary.json
# The error types of the campaign's files: (their name, the position of `code` among their arguments)
CALLS = {"Rule": None, "FieldIssue": 2, "DispersionError": 2, "CampaignDirError": 1}
MESSAGES = [ROOT / "web/src/i18n/messages.ts", ROOT / "web/src/i18n/ruleMessages.ts"]


def _calls():
    for path in SOURCES:
        src = path.read_text(encoding="utf-8")
        for node in ast.walk(ast.parse(src)):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) in CALLS:
                yield path, node


def _code(node: ast.Call):
    """The code a Rule(...) or FieldIssue(...) call gives (None without one; "<expr>" when computed)."""
    for kw in node.keywords:
        if kw.arg == "code":
            return kw.value.value if isinstance(kw.value, ast.Constant) else "<expr>"
    at = CALLS[node.func.id]
    if at is not None and len(node.args) > at:
        a = node.args[at]
        return a.value if isinstance(a, ast.Constant) else "<expr>"
    return None


def test_every_rule_has_a_code():
    missing = [f"{p.relative_to(ROOT)}:{n.lineno}" for p, n in _calls() if not _code(n)]
    assert not missing, f"rules without a message code: {missing}"


def test_every_code_is_worded_in_spanish_by_the_page():
    from impulso.scenario.issues import _BOUNDS, _SIMPLE

    codes = {c for _, n in _calls() if (c := _code(n)) and c != "<expr>"}
    codes |= {code for code, _ in _SIMPLE.values()} | set(_BOUNDS)
    codes |= {
        "required",
        "one_of",
        "vector3",
        "too_few_items",
        "too_many_items",
        "text_too_long",
        "invalid",
    }  # _reason's own
    ts = "\n".join(p.read_text(encoding="utf-8") for p in MESSAGES)
    unworded = sorted(
        c for c in codes if f'case "{c}"' not in ts and not re.search(rf"\b{c}: \(", ts)
    )
    assert not unworded, f"codes the page does not word: {unworded}"

"""`impulso run SCENARIO [--out DIR] [--csv] [--compare MODEL] [--export oem,aem,czml] [--quiet | --json]`.

`SCENARIO` may be `-`: the scenario is read from standard input. `--json` prints the summary
(summary.json's content) as JSON on standard output and nothing else; `--quiet` prints nothing
but errors and warnings (on standard error).

The propagation runs in a worker thread so the main thread can take Ctrl-C: it raises the
core's cancel flag, waits for the worker to stop, and exits cleanly.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

import typer
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from impulso.cli.common import BAD_INPUT, err, fail, handle_errors, load_scenario, out, output_dir

MODELS = ("nonlinear", "thesis_linear")


def run_cancellable(
    work: Callable[[Any, Callable[[float], None]], Any], progress: Progress, task
) -> Any:
    """Run `work(cancel_token, progress_fn)` in a thread; Ctrl-C cancels it."""
    from impulso.native import core

    token = core().CancelToken()
    box: dict[str, Any] = {}
    done = threading.Event()

    def report(fraction: float) -> None:
        progress.update(task, completed=max(0.0, min(1.0, float(fraction))))

    def target() -> None:
        try:
            box["value"] = work(token, report)
        except BaseException as e:  # handed to the main thread
            box["error"] = e
        finally:
            done.set()

    # Wait on an Event, not Thread.join: before Python 3.13 a join interrupted by Ctrl-C
    # marks the thread finished while it still runs (CPython gh-90882).
    threading.Thread(target=target, name="impulso-run", daemon=True).start()
    try:
        while not done.wait(0.1):
            pass
    except KeyboardInterrupt:
        token.cancel()
        done.wait()
        if "error" not in box:
            raise
    if "error" in box:
        raise box["error"]
    return box["value"]


def summary_table(result) -> Table:
    from impulso.results.summary_rows import summary_rows, title

    t = Table(title=title(result), show_header=True)
    t.add_column("quantity")
    t.add_column("value", justify="right")
    for k, v in summary_rows(result):
        t.add_row(k, v)
    return t


def comparison_table(comparison) -> Table:
    from impulso.results.summary_rows import comparison_rows

    ref, other = comparison.models
    t = Table(title=f"{other} − {ref}: largest difference over the run")
    t.add_column("quantity")
    t.add_column("max |difference|", justify="right")
    for label, value in comparison_rows(comparison):
        t.add_row(label, value)
    return t


def export_formats(value: str | None, out_dir: Path | None) -> list[str]:
    """The formats of `--export` (checked before the run, which may be long)."""
    from impulso.results.exports import FORMATS

    if value is None:
        return []
    formats = [f.strip().lower() for f in value.split(",") if f.strip()]
    unknown = [f for f in formats if f not in FORMATS]
    if unknown or not formats:
        raise fail(
            f"--export: must be a comma-separated list of {', '.join(FORMATS)} (got {value!r})",
            BAD_INPUT,
        )
    if out_dir is None:
        raise fail("--export: needs --out DIR to write into", BAD_INPUT)
    return list(dict.fromkeys(formats))


def write_exports(result, formats: list[str], out_dir: Path) -> dict[str, Path]:
    from impulso.results.exports import export, file_name

    return {
        f: export(result, f, Path(out_dir) / file_name(result.scenario.name, f)) for f in formats
    }


@handle_errors
def run(
    scenario: str = typer.Argument(
        ..., help="Scenario file (YAML or JSON), or - for standard input."
    ),
    out_dir: Path | None = typer.Option(
        None, "--out", "-o", help="Write timeseries, summary.json and report.png here."
    ),
    csv: bool = typer.Option(False, "--csv", help="Also write timeseries.csv."),
    compare: str | None = typer.Option(
        None,
        "--compare",
        help="Also run with this attitude model (nonlinear or thesis_linear) and plot the differences.",
    ),
    report: bool = typer.Option(True, "--report/--no-report", help="Draw report.png."),
    export: str | None = typer.Option(
        None,
        "--export",
        help="Also write these formats into --out, comma-separated: oem, aem, czml (NAME.oem, ...).",
    ),
    quiet: bool = typer.Option(
        False, "--quiet", "-q", help="Print nothing but warnings and errors (on standard error)."
    ),
    as_json: bool = typer.Option(
        False,
        "--json",
        help="Print the summary (summary.json) as JSON on standard output, nothing else.",
    ),
) -> None:
    """Propagate a scenario; print the final state; write the results with --out."""
    from impulso.simulate import compare as compare_models
    from impulso.simulate import simulate

    if compare is not None and compare not in MODELS:
        raise fail(f"--compare: must be one of {', '.join(MODELS)} (got {compare!r})", BAD_INPUT)
    formats = export_formats(export, out_dir)
    s = load_scenario(scenario)
    output_dir(out_dir)
    for w in s.warnings():
        err().print(f"[yellow]warning:[/] {w}", markup=True, highlight=False, soft_wrap=True)
    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        TextColumn("{task.percentage:>5.1f}%"),
        TimeElapsedColumn(),
        console=err(),
        transient=True,
        disable=quiet or as_json,
    ) as bar:
        task = bar.add_task(f"simulating {s.name}", total=1.0)
        if compare:
            value = run_cancellable(
                lambda tok, cb: compare_models(s, compare, progress=cb, cancel=tok), bar, task
            )
        else:
            value = run_cancellable(lambda tok, cb: simulate(s, progress=cb, cancel=tok), bar, task)
    result = value.reference if compare else value
    for w in result.warnings():  # what the run itself found (an rk4 step that turned the body fast)
        err().print(f"[yellow]warning:[/] {w}", markup=True, highlight=False, soft_wrap=True)
    paths = {}
    if out_dir is not None:
        paths = value.save(out_dir, csv=csv, report=report)
        paths.update(write_exports(result, formats, out_dir))
    if as_json:
        print(json.dumps(json_summary(value, paths), indent=2, allow_nan=False))
        return
    if quiet:
        return
    console = out()
    console.print(summary_table(result))
    if compare:
        console.print(comparison_table(value))
    if paths:
        console.print(
            f"wrote {', '.join(str(p) for p in paths.values())}", markup=False, soft_wrap=True
        )


def json_summary(value, paths: dict) -> dict:
    """What --json prints: the summary; with --compare, `comparison` (the models and each
    quantity's largest |difference|); with --out, `files` (what was written)."""
    from impulso.results.result import Comparison, jsonable

    if isinstance(value, Comparison):
        data = dict(value.reference.summary)
        data["comparison"] = jsonable({"models": list(value.models), "max_abs": value.max_abs()})
    else:
        data = dict(value.summary)
    if paths:
        data["files"] = {k: str(p) for k, p in paths.items()}
    return data

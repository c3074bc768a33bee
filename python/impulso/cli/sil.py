"""`impulso sil SCENARIO --listen tcp://HOST:PORT [--realtime] [--speed X] [--out DIR]`: fly the
scenario with flight software over TCP deciding the valves (docs/sil.md)."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

from impulso.cli.common import err, handle_errors, load_scenario, out, output_dir


def with_external(s, listen: str | None, realtime: bool, speed: float | None):
    """The scenario with `control.law: external` and the command line's settings on top."""
    from impulso.scenario import Scenario

    d = s.model_dump(mode="json")
    control = d.get("control") or {}
    external = dict(control.get("external") or {})
    if listen is not None:
        external["listen"] = listen
    if realtime:
        external["realtime"] = True
    if speed is not None:
        external["speed"] = speed
    control.update(law="external", external=external)
    d["control"] = control
    return Scenario.from_dict(d)


@handle_errors
def sil(
    scenario: str = typer.Argument(
        ..., help="Scenario file (YAML or JSON), or - for standard input."
    ),
    listen: str | None = typer.Option(
        None,
        "--listen",
        help="Where to wait for the flight software, tcp://HOST:PORT (default tcp://127.0.0.1:5555).",
    ),
    realtime: bool = typer.Option(
        False, "--realtime", help="Pace to the wall clock; a late answer holds the last command."
    ),
    speed: float | None = typer.Option(
        None, "--speed", help="--realtime: simulated seconds per wall-clock second."
    ),
    out_dir: Path | None = typer.Option(
        None, "--out", "-o", help="Write timeseries, summary.json and report.png here."
    ),
) -> None:
    """Fly a scenario with external flight software deciding the valves, over TCP."""
    from impulso.cli.run import run_cancellable, summary_table
    from impulso.simulate import simulate

    s = with_external(load_scenario(scenario), listen, realtime, speed)
    output_dir(out_dir)
    ext = s.control.external
    err().print(
        f"waiting for flight software on tcp://{ext.address()} (up to {ext.wait_s:g} s)",
        markup=False,
    )
    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        TextColumn("{task.percentage:>5.1f}%"),
        TimeElapsedColumn(),
        console=err(),
        transient=True,
    ) as bar:
        task = bar.add_task(f"flying {s.name} with the flight software", total=1.0)
        result = run_cancellable(lambda tok, cb: simulate(s, progress=cb, cancel=tok), bar, task)
    out().print(summary_table(result))
    if out_dir is not None:
        paths = result.save(out_dir)
        out().print(
            f"wrote {', '.join(str(p) for p in paths.values())}", markup=False, soft_wrap=True
        )

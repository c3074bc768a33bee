"""`impulso lifetime SCENARIO`: propagate until reentry; print when, write the history and a plot."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from impulso.cli.common import BAD_INPUT, err, fail, handle_errors, load_scenario, out, output_dir
from impulso.cli.run import run_cancellable


@handle_errors
def lifetime(
    scenario: str = typer.Argument(
        ..., help="Scenario file (YAML or JSON) with environment.drag, or - for standard input."
    ),
    max_years: float = typer.Option(
        25.0, "--max-years", help="Stop after this many years if it has not reentered."
    ),
    stop_km: float = typer.Option(
        100.0, "--stop-km", help="Reentry: the altitude the run ends at, km."
    ),
    row_step_h: float = typer.Option(6.0, "--row-step-h", help="Hours between the history's rows."),
    out_dir: Path | None = typer.Option(
        None, "--out", "-o", help="Write lifetime.parquet, lifetime.json and lifetime.png here."
    ),
    as_json: bool = typer.Option(False, "--json", help="Print the summary as JSON."),
) -> None:
    """Propagate a scenario until it reenters (or --max-years pass): the date, the days, the orbits."""
    from impulso.analysis.lifetime import LifetimeError, lifetime_problem
    from impulso.analysis.lifetime import lifetime as run_lifetime

    s = load_scenario(scenario)
    output_dir(out_dir)
    try:
        lifetime_problem(
            s, max_years=max_years, stop_altitude_km=stop_km, row_step_s=row_step_h * 3600.0
        )
    except LifetimeError as e:
        raise fail(str(e), BAD_INPUT) from None
    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        TextColumn("{task.percentage:>5.1f}%"),
        TimeElapsedColumn(),
        console=err(),
        transient=True,
    ) as bar:
        task = bar.add_task(f"lifetime of {s.name}", total=1.0)
        life = run_cancellable(
            lambda tok, cb: run_lifetime(
                s,
                max_years=max_years,
                stop_altitude_km=stop_km,
                row_step_s=row_step_h * 3600.0,
                progress=cb,
                cancel=tok,
            ),
            bar,
            task,
        )
    summary = life.summary()
    console = out()
    if as_json:
        typer.echo(json.dumps(summary, indent=2))
    else:
        t = Table(title=f"lifetime of {s.name}")
        t.add_column("quantity")
        t.add_column("value", justify="right")
        if life.reentered:
            t.add_row("reentry", f"{summary['reentry_epoch'][:19]}Z (below {stop_km:g} km)")
            t.add_row(
                "lifetime",
                f"{summary['lifetime_days']:.2f} days ({summary['lifetime_days'] / 365.25:.3f} years)",
            )
        else:
            t.add_row("reentry", f"none within {max_years:g} years")
        t.add_row("orbits", f"{summary['orbits']:.0f}")
        t.add_row(
            "initial perigee / apogee",
            f"{summary['initial_perigee_km']:.1f} / {summary['initial_apogee_km']:.1f} km",
        )
        t.add_row("final perigee", f"{summary['final_perigee_km']:.1f} km")
        t.add_row("solver", f"{summary['steps']:,} steps in {summary['wall_time_s']:.2f} s")
        console.print(t)
    if out_dir is not None:
        import pyarrow as pa
        import pyarrow.parquet as pq

        out_dir.mkdir(parents=True, exist_ok=True)
        cols = {k: v for k, v in life.columns.items()}
        cols["perigee_km"], cols["apogee_km"] = life.perigee_km(), life.apogee_km()
        pq.write_table(pa.table(cols), out_dir / "lifetime.parquet")
        (out_dir / "lifetime.json").write_text(json.dumps(summary, indent=2) + "\n")
        life.plot(out_dir / "lifetime.png")
        if not as_json:
            console.print(
                f"wrote {out_dir}/lifetime.parquet, lifetime.json, lifetime.png",
                markup=False,
                soft_wrap=True,
            )

"""`impulso plan SCENARIO --target KEY=VALUE [--at-s T] [--out DIR]`: plan a burn, fly it in
6-DOF, and report what it achieved (docs/plan.md)."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from impulso.cli.common import err, handle_errors, load_scenario, out, output_dir


def plan_table(p, figures: dict) -> Table:
    t = Table(title=f"plan: {p.target.kind} = {p.target.value}")
    t.add_column("quantity")
    t.add_column("value", justify="right")
    got = figures["achieved"]
    shown = ", ".join(f"{x:.6g}" for x in got) if isinstance(got, list) else f"{got:.6g}"
    rows = [
        ("achieved", shown + (f" ({figures['note']})" if figures["note"] else "")),
        (
            "error",
            f"{100 * figures['relative_error']:.3g} % of the change asked"
            + (f" after {figures['corrections']} correction(s)" if figures["corrections"] else ""),
        ),
        ("impulse", f"{p.dv_m_s:.6g} m/s at t = {p.impulse_at_s:.6g} s, {p.toward}"),
        (
            "burn",
            f"body {p.axis} at {p.force_N:.4g} N from {p.burn_start_s:.6g} s for {p.burn_s:.6g} s",
        ),
        ("slew allowed", f"{p.slew_s:.4g} s"),
        (
            "propellant",
            f"{figures['propellant_kg']:.6g} kg (Tsiolkovsky for the burn alone: {p.propellant_tsiolkovsky_kg:.6g} kg)",
        ),
    ]
    for row in rows:
        t.add_row(*row)
    return t


@handle_errors
def plan(
    scenario: str = typer.Argument(
        ..., help="Scenario file (YAML or JSON), or - for standard input."
    ),
    target: str = typer.Option(
        ...,
        "--target",
        help="delta_a_m=M, apogee_km=H, perigee_km=H, delta_i_deg=D or dv_eci_m_s=X,Y,Z (with --at-s).",
    ),
    at_s: float | None = typer.Option(
        None, "--at-s", help="dv_eci_m_s: when the impulse is given, s."
    ),
    out_dir: Path | None = typer.Option(
        None, "--out", "-o", help="Write plan.yaml, the run's files and summary.json with `plan`."
    ),
) -> None:
    """Plan a burn for an orbit target, fly it with the thrusters in 6-DOF, report what it achieved."""
    from impulso.analysis.burn_plan import Target, fly
    from impulso.cli.run import run_cancellable
    from impulso.results.result import jsonable
    from impulso.scenario.io import scenario_to_yaml
    from impulso.simulate import simulate

    s = load_scenario(scenario)
    goal = Target.parse(target, at_s)
    output_dir(out_dir)
    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        TextColumn("{task.percentage:>5.1f}%"),
        TimeElapsedColumn(),
        console=err(),
        transient=True,
    ) as bar:
        task = bar.add_task(f"flying the plan for {s.name}", total=1.0)

        def simulate_fn(planned):
            bar.reset(task)
            return run_cancellable(
                lambda tok, cb: simulate(planned, progress=cb, cancel=tok), bar, task
            )

        p, result, figures = fly(s, goal, simulate_fn=simulate_fn)
    out().print(plan_table(p, figures))
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        (out_dir / "plan.yaml").write_text(scenario_to_yaml(p.scenario))
        # summary.json carries the plan beside the run's own figures.
        result.summary["plan"] = jsonable(figures)
        paths = result.save(out_dir)
        out().print(
            f"wrote {out_dir / 'plan.yaml'}, {', '.join(str(x) for x in paths.values())}",
            markup=False,
            soft_wrap=True,
        )

"""`impulso layout SCENARIO [--json] [--out DIR]`: what the thruster layout can do (docs/layouts.md)."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.table import Table

from impulso.cli.common import err, handle_errors, load_scenario, out, output_dir


def _g(x: float | None, spec: str = ".4g") -> str:
    return "—" if x is None else f"{x:{spec}}"


def _share(x: float, nominal: float) -> str:
    """A failure's figure as a share of the nominal one; red where an axis is lost."""
    if nominal <= 0:
        return "—"
    pct = 100.0 * x / nominal
    text = f"{pct:.0f}%"
    return f"[bold red]{text}[/]" if pct < 1e-3 else (text if pct > 99.95 else f"[yellow]{text}[/]")


def tables(report) -> list[Table]:
    import numpy as np

    from impulso.engine.layout import AXES, pushing_axes

    lay, t, f = report.layout, report.torque, report.force
    verdict = (
        "3-axis controllable" if report.controllable else "[bold red]not 3-axis controllable[/]"
    )
    axes = Table(title=f"{report.name}: {lay.n} thrusters, {verdict}")
    for col in (
        "body axis",
        "largest pure torque (N·m)",
        "force per torque (N per N·m)",
        "propellant per angular impulse (kg per N·m·s)",
        "largest force, no torque (N)",
    ):
        axes.add_column(col, justify="left" if col == "body axis" else "right")
    for a in AXES:
        reach = t.max_along[a]
        axes.add_row(
            a,
            _g(reach) if reach > 0 else "[bold red]0[/]",
            _g(report.force_per_torque[a]),
            _g(report.propellant_per_angular_impulse[a]),
            _g(report.force_max_torque_free[a]),
        )
    sets = Table(title="attainable sets (duties in [0, 1])")
    for col in ("set", "rank", "volume", "in every direction", "vertices"):
        sets.add_column(col, justify="left" if col == "set" else "right")
    sets.add_row(
        "torque",
        str(t.rank),
        f"{t.volume:.4g} (N·m)³",
        f"{t.inscribed_radius:.4g} N·m",
        str(len(t.vertices)),
    )
    sets.add_row(
        "force",
        str(f.rank),
        f"{f.volume:.4g} N³",
        f"{f.inscribed_radius:.4g} N",
        str(len(f.vertices)),
    )

    off = Table(title="one thruster stuck off: largest pure torque, share of nominal")
    off.add_column("thruster", justify="right")
    for a in AXES:
        off.add_column(a, justify="right")
    off.add_column("axes lost")
    off.add_column("3-axis", justify="center")
    off.add_column("pushes (N per N·m)")
    for o in report.stuck_off:
        off.add_row(
            str(o.thruster),
            *(_share(o.torque_max[a], t.max_along[a]) for a in AXES),
            ", ".join(o.lost_axes) or "none",
            "yes" if o.controllable else "[bold red]no[/]",
            ", ".join(f"{a} {v:.3g}" for a, v in pushing_axes(o.force_per_torque).items())
            or "none",
        )
    on = Table(title="one thruster stuck on: what the others can cancel")
    for col in ("thruster", "cancelled", "|τ| left (N·m)", "|F| left (N)", *AXES):
        on.add_column(col, justify="right")
    for o in report.stuck_on:
        on.add_row(
            str(o.thruster),
            "yes" if o.cancellable else "[bold red]no[/]",
            f"{np.linalg.norm(o.residual_torque_b):.3g}",
            f"{np.linalg.norm(o.residual_force_b):.3g}",
            *(_share(o.torque_max[a], t.max_along[a]) for a in AXES),
        )
    return [axes, sets, off, on]


@handle_errors
def layout(
    scenario: str = typer.Argument(
        ..., help="Scenario file (YAML or JSON), or - for standard input."
    ),
    as_json: bool = typer.Option(
        False, "--json", help="Print the figures as JSON instead of tables."
    ),
    out_dir: Path | None = typer.Option(
        None, "--out", "-o", help="Write layout.json and layout.png here."
    ),
    real: bool = typer.Option(
        False,
        "--real",
        help="The thrusters as the hardware has them (thrusters.errors applied), not the table.",
    ),
) -> None:
    """What the thruster layout can do: torque and force sets, controllability, failures."""
    from impulso.analysis.layout import analyse_scenario

    s = load_scenario(scenario)
    output_dir(out_dir)
    report = analyse_scenario(s, real=real)
    data = report.to_dict()
    console = out()
    if as_json:
        typer.echo(json.dumps(data, indent=2))
    else:
        for t in tables(report):
            console.print(t)
    if out_dir is not None:
        from impulso.analysis.layout_plot import render_layout

        out_dir.mkdir(parents=True, exist_ok=True)
        (out_dir / "layout.json").write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
        png = render_layout(report, out_dir / "layout.png")
        # With --json, stdout is the JSON alone.
        (err() if as_json else console).print(
            f"wrote {out_dir / 'layout.json'}, {png}", markup=False, soft_wrap=True
        )

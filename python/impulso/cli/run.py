"""`impulso run SCENARIO [--out DIR] [--csv] [--compare MODEL]`.

The propagation runs in a worker thread so the main thread can take Ctrl-C: it raises the
core's cancel flag, waits for the worker to stop, and exits cleanly.
"""

from __future__ import annotations

import math

import threading
from pathlib import Path
from typing import Any, Callable, Optional

import typer
from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from impulso.cli.common import BAD_INPUT, err, fail, handle_errors, load_scenario, out

MODELS = ("nonlinear", "thesis_linear")


def run_cancellable(work: Callable[[Any, Callable[[float], None]], Any], progress: Progress, task) -> Any:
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


def _fmt(x: Any, spec: str = ".6g", unit: str = "") -> str:
    if x is None:
        return "—"
    if isinstance(x, (int, float)):
        return f"{x:{spec}}" + (f" {unit}" if unit else "")
    return str(x)


def _ground(f: dict) -> str:
    """WGS84 latitude, longitude and height of the last row (NaN without Earth orientation)."""
    lat, lon, h = f.get("lat_deg"), f.get("lon_deg"), f.get("height_m")
    if not all(isinstance(x, float) and math.isfinite(x) for x in (lat, lon, h)):
        return "-"
    return f"{lat:.4f} / {lon:.4f} deg, {h / 1e3:.4f} km (WGS84)"


def summary_table(result) -> Table:
    s = result.summary
    f, a, sol = s["final"], s["analytic"], s["solver"]
    km = lambda m: None if m is None else m / 1e3  # noqa: E731
    t = Table(title=f"{result.scenario.name}: final state at t = {f['t_s']:g} s", show_header=True)
    t.add_column("quantity")
    t.add_column("value", justify="right")
    rows = [
        ("semi-major axis", _fmt(km(f["a_m"]), ".6f", "km")),
        ("Δa (simulated)", _fmt(f["a_m"] - float(result.columns["a_m"][0]), ".6g", "m")),
        *(
            [("Δa (mean, J2 short period removed)", _fmt(s["mean"]["delta_a_m"], ".6g", "m"))]
            if s.get("mean")
            else []
        ),
        ("Δa (impulse estimate)", _fmt(a["delta_a_m"], ".6g", "m")),
        ("eccentricity", _fmt(f["e"], ".6g")),
        ("inclination", _fmt(f["i_deg"], ".6g", "deg")),
        ("apogee altitude", _fmt(km(f["apogee_altitude_m"]), ".4f", "km")),
        ("perigee altitude", _fmt(km(f["perigee_altitude_m"]), ".4f", "km")),
        ("orbit", f["orbit_kind"] + ("" if f["orbit_kind"] == "elliptic" else " (escape)")),
        ("period", _fmt(f["period_s"], ".6f", "s")),
        ("orbital speed", _fmt(f["speed_m_s"], ".6f", "m/s")),
        ("latitude / longitude / height", _ground(f)),
        ("roll / pitch / yaw", f"{f['roll_deg']:.4f} / {f['pitch_deg']:.4f} / {f['yaw_deg']:.4f} deg"),
        (
            "body rate x / y / z",
            " / ".join(f"{v:.5g}" for v in (f["wx_rad_s"], f["wy_rad_s"], f["wz_rad_s"])) + " rad/s",
        ),
        ("Δv (∫|F|/m dt)", _fmt(s["delta_v_m_s"], ".6g", "m/s")),
        ("impulse", _fmt(s["impulse_N_s"], ".6g", "N·s")),
        ("propellant", _fmt(s["propellant_kg"], ".6g", "kg")),
        ("final mass", _fmt(f["mass_kg"], ".6g", "kg")),
        *(
            [
                (
                    "control",
                    f"{sum(s['control']['pulses'].values())} pulses, "
                    f"{sum(s['control']['on_time_s'].values()):.4g} s on; last hold error "
                    f"{s['control']['last_attitude_error_deg']:.3g} deg",
                ),
                *(
                    ("burn", f"at {b['at_s']:g} s: {b['given_m_s']:.6g} of {b['dv_m_s']:g} m/s")
                    for b in s["control"]["burns"]
                ),
                *(
                    [("flight software", f"{x['exchanges']} periods exchanged, {x['late']} late")]
                    if (x := s["control"].get("external"))
                    else []
                ),
            ]
            if s.get("control")
            else []
        ),
        (
            "solver",
            f"{sol['method']}: {sol['steps']} steps ({sol['rejected']} rejected), "
            f"{sol['evaluations']} evaluations, {sol['wall_time_s'] * 1e3:.1f} ms",
        ),
    ]
    for k, v in rows:
        t.add_row(k, v)
    return t


def comparison_table(comparison) -> Table:
    ref, other = comparison.models
    m = comparison.max_abs()
    t = Table(title=f"{other} − {ref}: largest difference over the run")
    t.add_column("quantity")
    t.add_column("max |difference|", justify="right")
    for key, label, unit in (
        ("wx_deg_s", "rate x", "deg/s"),
        ("wy_deg_s", "rate y", "deg/s"),
        ("wz_deg_s", "rate z", "deg/s"),
        ("roll_deg", "roll", "deg"),
        ("pitch_deg", "pitch", "deg"),
        ("yaw_deg", "yaw", "deg"),
        ("radius_m", "radius", "m"),
        ("speed_m_s", "speed", "m/s"),
    ):
        t.add_row(label, f"{m[key]:.4g} {unit}")
    return t


@handle_errors
def run(
    scenario: str = typer.Argument(..., help="Scenario file (YAML or JSON), or - for standard input."),
    out_dir: Optional[Path] = typer.Option(None, "--out", "-o", help="Write timeseries, summary.json and report.png here."),
    csv: bool = typer.Option(False, "--csv", help="Also write timeseries.csv."),
    compare: Optional[str] = typer.Option(
        None, "--compare", help="Also run with this attitude model (nonlinear or thesis_linear) and plot the differences."
    ),
    report: bool = typer.Option(True, "--report/--no-report", help="Draw report.png."),
) -> None:
    """Propagate a scenario; print the final state; write the results with --out."""
    from impulso.simulate import compare as compare_models
    from impulso.simulate import simulate

    if compare is not None and compare not in MODELS:
        raise fail(f"--compare: must be one of {', '.join(MODELS)} (got {compare!r})", BAD_INPUT)
    s = load_scenario(scenario)
    for w in s.warnings():
        err().print(f"[yellow]warning:[/] {w}", markup=True, highlight=False, soft_wrap=True)
    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        TextColumn("{task.percentage:>5.1f}%"),
        TimeElapsedColumn(),
        console=err(),
        transient=True,
    ) as bar:
        task = bar.add_task(f"simulating {s.name}", total=1.0)
        if compare:
            value = run_cancellable(lambda tok, cb: compare_models(s, compare, progress=cb, cancel=tok), bar, task)
        else:
            value = run_cancellable(lambda tok, cb: simulate(s, progress=cb, cancel=tok), bar, task)
    result = value.reference if compare else value
    console = out()
    console.print(summary_table(result))
    if compare:
        console.print(comparison_table(value))
    if out_dir is not None:
        paths = value.save(out_dir, csv=csv, report=report)
        console.print(f"wrote {', '.join(str(p) for p in paths.values())}", markup=False, soft_wrap=True)

"""`impulso mc SCENARIO --dispersions FILE [--samples N] [--seed S] --out DIR [--scheduler
tcp://HOST:PORT] [--resume]`: a Monte Carlo campaign or a sweep (docs/campaigns.md); with
`--sample K`, sample K's realised scenario instead, to rerun it with `impulso run`."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)
from rich.table import Table

from impulso.cli.common import (
    BAD_INPUT,
    FAILURE,
    err,
    fail,
    handle_errors,
    load_scenario,
    out,
    output_dir,
)


def _summary_table(summary: dict) -> Table:
    t = Table(
        title=f"{summary['name']}: {summary['samples']} samples ({summary['ok']} ok, {summary['invalid']} invalid, "
        f"{summary['failed']} failed) in {summary['wall_time_s']:.1f} s"
    )
    t.add_column("figure", no_wrap=True)
    for col in ("mean", "std", "p5", "p95", "max"):
        t.add_column(col, justify="right")
    for name, s in summary["figures"].items():
        if s.get("count", 0) == 0 or "@" in name:
            continue
        p = s["percentiles"]
        t.add_row(name, *(f"{x:.5g}" for x in (s["mean"], s["std"], p["p5"], p["p95"], s["max"])))
    return t


def _series(text: str | None, total: int) -> list[int] | None:
    """--series: None (not asked), [] (the worst cases, known once the campaign ran) or indices."""
    if text is None:
        return None
    if text.strip() == "worst":
        return []
    try:
        ks = [int(x) for x in text.split(",")]
    except ValueError:
        raise fail(
            f"--series: must be 'worst' or sample indices separated by commas (got {text!r})",
            BAD_INPUT,
        ) from None
    bad = [k for k in ks if not 0 <= k < total]
    if bad:
        raise fail(
            f"--series: sample {bad[0]} does not exist (the campaign has samples 0 to {total - 1})",
            BAD_INPUT,
        )
    return ks


@handle_errors
def mc(
    scenario: str = typer.Argument(
        ..., help="Base scenario file (YAML or JSON), or - for standard input."
    ),
    dispersions: Path = typer.Option(
        ..., "--dispersions", "-d", help="What to vary (YAML; docs/campaigns.md)."
    ),
    out_dir: Path | None = typer.Option(
        None, "--out", "-o", help="Write samples.parquet, summary.json and mc_report.png here."
    ),
    samples: int | None = typer.Option(
        None, "--samples", "-n", help="Samples (per grid point with a grid); overrides the file."
    ),
    seed: int | None = typer.Option(
        None, "--seed", help="Root seed; overrides the file (default 0)."
    ),
    scheduler: str | None = typer.Option(
        None,
        "--scheduler",
        help="An existing dask scheduler, tcp://HOST:PORT (default: a local cluster).",
    ),
    workers: int | None = typer.Option(
        None, "--workers", help="Local cluster: worker processes (default: one per core)."
    ),
    chunk_size: int | None = typer.Option(
        None, "--chunk-size", help="Samples per task (default: about 4 tasks per worker)."
    ),
    resume: bool = typer.Option(
        False, "--resume", help="Continue the campaign in --out, running only the chunks not saved."
    ),
    report: bool = typer.Option(True, "--report/--no-report", help="Draw mc_report.png."),
    series: str | None = typer.Option(
        None,
        "--series",
        help="Also write these samples' full runs to OUT/series/sample-K/: indices (3,17) or 'worst' (the five worst).",
    ),
    show: int | None = typer.Option(
        None,
        "--sample",
        help="Print sample K's realised scenario (YAML, for impulso run) and exit: no campaign runs.",
    ),
) -> None:
    """Run dispersed copies of a scenario on dask; write the samples, their statistics and a report."""
    from impulso.campaign import build_plan, load_dispersions
    from impulso.extras import require

    for flag, value, lo in (
        ("--samples", samples, 1),
        ("--seed", seed, 0),
        ("--workers", workers, 1),
        ("--chunk-size", chunk_size, 1),
    ):
        if value is not None and value < lo:
            raise fail(f"{flag}: must be at least {lo} (got {value})", BAD_INPUT)
    if seed is not None and seed >= 2**63:
        raise fail(f"--seed: must be less than 2**63 (got {seed})", BAD_INPUT)
    if scheduler is not None:
        from impulso.campaign.address import check_scheduler_address

        why = check_scheduler_address(scheduler)
        if why:
            raise fail(f"--scheduler: {why}", BAD_INPUT)
    if scheduler is not None and workers is not None:
        raise fail(
            "--workers: sizes the local cluster; with --scheduler the cluster's own workers run",
            BAD_INPUT,
        )
    s = load_scenario(scenario)
    d = load_dispersions(dispersions)
    plan = build_plan(s, d, samples=samples, seed=seed)
    if show is None:
        require("campaign")  # dask: say so before any work
    if show is not None:
        if not 0 <= show < plan.samples:
            raise fail(
                f"--sample: must be from 0 to {plan.samples - 1} (the campaign's samples; got {show})",
                BAD_INPUT,
            )
        _, realised = plan.scenario_of(
            show
        )  # an invalid one exits 2 with its rule, as impulso run would
        typer.echo(
            realised.model_copy(update={"name": f"{s.name}-sample-{show}"}).to_yaml(), nl=False
        )
        return
    if out_dir is None:
        raise fail("--out: give the directory of the campaign's results", BAD_INPUT)
    output_dir(out_dir)
    chosen = _series(series, plan.samples)
    bad, checked, reasons = plan.check_draws()
    if bad:
        top = max(reasons, key=reasons.get)
        what = f"{bad} of the first {checked} samples ({100.0 * bad / checked:.3g} %)"
        if bad == checked:
            raise fail(f"every sample checked is an invalid scenario, e.g. {top}", BAD_INPUT)
        err().print(
            f"warning: {what} are invalid scenarios and will be recorded as such; the most common: {top}",
            markup=False,
            soft_wrap=True,
        )
    from impulso.campaign.runner import run_campaign

    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
        console=err(),
        transient=True,
    ) as bar:
        task = bar.add_task(f"campaign {s.name}", total=plan.samples)
        try:
            outcome = run_campaign(
                s,
                d,
                out_dir,
                samples=samples,
                seed=seed,
                scheduler=scheduler,
                workers=workers,
                chunk_size=chunk_size,
                resume=resume,
                report=report,
                progress=lambda done, total: bar.update(task, completed=done, total=total),
            )
        except KeyboardInterrupt:
            raise fail(
                f"interrupted: the chunks finished are saved in {out_dir}; continue with --resume",
                FAILURE,
            ) from None
        except OSError as e:
            if scheduler is not None and (
                "connect" in str(e).lower() or "timed out" in str(e).lower()
            ):
                raise fail(f"--scheduler: cannot reach {scheduler} ({e})", FAILURE) from None
            raise
    console = out()
    console.print(_summary_table(outcome.summary))
    if outcome.computed_chunks < outcome.chunks:
        console.print(
            f"resumed: {outcome.chunks - outcome.computed_chunks} of {outcome.chunks} chunks were saved already",
            markup=False,
        )
    if chosen is not None:
        from impulso.campaign.series import write_series

        for k, why in write_series(
            plan,
            out_dir,
            chosen if chosen else [c["sample"] for c in outcome.summary["worst"]["cases"]],
        ):
            err().print(
                f"warning: --series: sample {k} has no run to write ({why})",
                markup=False,
                soft_wrap=True,
            )
    console.print(
        f"{outcome.summary['samples_per_s']:.0f} samples/s; wrote {out_dir}/samples.parquet, summary.json"
        + (", mc_report.png" if report else "")
        + (", series/" if chosen is not None else ""),
        markup=False,
        soft_wrap=True,
    )

"""mc_report.png: histograms of the figures that vary, each figure against each varied path
(scatter), and the worst cases and failures listed. matplotlib's object API on an Agg canvas
(no pyplot state), as results/plots.py."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow as pa
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from impulso.campaign import figures as fig
from impulso.campaign.sampling import Plan

MAX_HISTOGRAMS = 12
MAX_SCATTER_FIGURES = 3
MAX_SCATTER_PATHS = 4  # the most telling: each panel costs about 40 ms to draw
# A scatter shows the first samples that ran, at most this many: the cloud's shape is there
# long before, and drawing 10,000 points in each of 24 panels took seconds.
MAX_SCATTER_POINTS = 2000
# The figures a scatter shows first, when they vary.
PREFERRED = (
    "attitude_error_deg",
    "rate_rad_s",
    "delta_v_m_s",
    "a_m",
    "propellant_kg",
    "perigee_altitude_m",
)


def _varying(table: pa.Table, names: list[str], ok: np.ndarray) -> dict[str, np.ndarray]:
    out = {}
    for n in names:
        x = table.column(n).to_numpy(zero_copy_only=False).astype(float)[ok]
        x = x[np.isfinite(x)]
        if len(x) > 1 and np.ptp(x) > 1e-12 * max(1.0, float(np.max(np.abs(x)))):
            out[n] = table.column(n).to_numpy(zero_copy_only=False).astype(float)
    return out


def _most_telling(varied: dict[str, np.ndarray], ys: list[np.ndarray], ok: np.ndarray) -> list[str]:
    """The varied paths by their strongest |correlation| with the plotted figures, first: with
    dozens of paths (a tolerance per thruster) the ones that matter are shown."""

    def strength(x: np.ndarray) -> float:
        best = 0.0
        for y in ys:
            m = ok & np.isfinite(x) & np.isfinite(y)
            if m.sum() > 2 and np.std(x[m]) > 0 and np.std(y[m]) > 0:
                best = max(best, abs(float(np.corrcoef(x[m], y[m])[0, 1])))
        return best

    return sorted(varied, key=lambda c: -strength(varied[c]))


def render_report(table: pa.Table, plan: Plan, summary: dict, path: str | Path) -> Path:
    status = np.array(table.column("status").to_pylist(), dtype=object)
    ok = status == "ok"
    figs = _varying(table, fig.names(plan.scenario.control is not None, plan.collect), ok)
    varied = _varying(
        table, [c for c, numeric in plan.columns().items() if numeric], np.ones(len(table), bool)
    )
    hist = list(figs)[:MAX_HISTOGRAMS]
    scatter_figs = ([n for n in PREFERRED if n in figs] + [n for n in figs if n not in PREFERRED])[
        :MAX_SCATTER_FIGURES
    ]
    scatter_paths = _most_telling(varied, [figs[n] for n in scatter_figs], ok)[:MAX_SCATTER_PATHS]
    hist_rows = -(-len(hist) // 4)
    rows = hist_rows + len(scatter_figs) + 1
    cols = max(4, len(scatter_paths))
    # Fixed margins, not the constrained layout: with two dozen panels it took longer than the
    # drawing itself.
    figure = Figure(figsize=(2.8 * cols, 2.4 * rows), dpi=90)
    FigureCanvasAgg(figure)
    grid = figure.add_gridspec(
        rows, cols, left=0.05, right=0.99, bottom=0.02, top=1 - 0.35 / rows, wspace=0.45, hspace=0.6
    )
    figure.suptitle(
        f"{plan.scenario.name}: {summary['samples']} samples, {summary['ok']} ok, {summary['invalid']} invalid, "
        f"{summary['failed']} failed (seed {plan.seed})",
        fontsize=12,
    )
    for k, n in enumerate(hist):
        ax = figure.add_subplot(grid[k // 4, k % 4])
        x = figs[n][ok]
        # One polygon per histogram (stepfilled), not a patch per bin.
        ax.hist(
            x[np.isfinite(x)],
            bins=min(50, max(5, int(np.sqrt(ok.sum())))),
            color="#3b6ea5",
            histtype="stepfilled",
        )
        ax.set_title(n, fontsize=9)
        _few_ticks(ax, 7)
    shown = np.flatnonzero(ok)[:MAX_SCATTER_POINTS]
    for i, n in enumerate(scatter_figs):
        for j, c in enumerate(scatter_paths):
            ax = figure.add_subplot(grid[hist_rows + i, j])
            ax.plot(
                varied[c][shown],
                figs[n][shown],
                ".",
                markersize=2,
                alpha=0.5,
                color="#a53b3b",
                rasterized=True,
            )
            ax.set_xlabel(c, fontsize=7)
            ax.set_ylabel(n, fontsize=7)
            _few_ticks(ax, 6)
    ax = figure.add_subplot(grid[rows - 1, :])
    ax.axis("off")
    ax.text(
        0.0,
        1.0,
        _listing(summary),
        va="top",
        ha="left",
        family="monospace",
        fontsize=8,
        transform=ax.transAxes,
    )
    # Light compression: the level-6 default took a tenth of the drawing for a few % of the size.
    figure.savefig(path, format="png", pil_kwargs={"compress_level": 1})
    return Path(path)


def _few_ticks(ax, size: int) -> None:
    """Three or four ticks an axis: each tick is five artists, and their making was most of the
    report's time."""
    ax.xaxis.set_major_locator(MaxNLocator(3))
    ax.yaxis.set_major_locator(MaxNLocator(3))
    ax.tick_params(labelsize=size)


def _listing(summary: dict) -> str:
    worst = summary["worst"]
    lines = [f"worst cases by {worst['by']}:"]
    for case in worst["cases"]:
        lines.append(f"  sample {case['sample']}: {worst['by']} = {case[worst['by']]:.6g}")
    if not worst["cases"]:
        lines.append("  (no sample ran)")
    if summary["failures"]:
        lines.append(f"failures ({summary['invalid'] + summary['failed']}), the first:")
        for f in summary["failures"][:4]:
            lines.append(f"  sample {f['sample']} ({f['status']}): {(f['error'] or '')[:110]}")
    return "\n".join(lines)

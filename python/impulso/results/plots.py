"""report.png: the thesis's plots (its Figures 33–41), made better; and the model comparison
(its section 4.5.2, Figures 43–51) as differences against the reference model.

Uses matplotlib's object API on an Agg canvas, never pyplot's global state, so reports can be
drawn from several threads at once (the server does). User text (the scenario's name) is drawn
as plain text, never parsed as mathtext: `$` in a name is a dollar sign. A report is rendered
in memory and then written under a temporary name and renamed, so a failure leaves no half-written
image behind.
"""

from __future__ import annotations

import io
import os
import tempfile
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from impulso.results.result import CONTROL_COLUMNS

MAX_POINTS = 20_000  # per line; longer series are decimated (the files keep every row)
FIRING_COLOR = "#f4a261"


def _time_axis(t: np.ndarray) -> tuple[np.ndarray, str]:
    span = float(t[-1] - t[0]) if len(t) else 0.0
    for limit, scale, unit in ((2e3, 1.0, "s"), (3 * 3600, 60.0, "min"), (3 * 86400, 3600.0, "h")):
        if span <= limit:
            return t / scale, unit
    return t / 86400.0, "days"


def _decimate(n: int) -> slice:
    return slice(None, None, max(1, n // MAX_POINTS))


def firing_intervals(result) -> list[tuple[float, float, int]]:
    """(start, end, thruster id) of every firing, clipped to the run."""
    s = result.scenario
    return [(f.start_s, min(f.end_s, s.duration_s), f.thruster) for f in s.firings]


# Spans closer than this fraction of the time axis are one span on the page (a pixel of 1100).
SPAN_MERGE = 1.0 / 4000


def merged_spans(spans, resolution: float) -> list[tuple[float, float]]:
    """The union of the (start, end) spans, with gaps under `resolution` closed: what the eye
    sees of them on a page, in as few rectangles as that takes."""
    out: list[list[float]] = []
    for a, b in sorted((float(a), float(b)) for a, b in spans):
        if out and a <= out[-1][1] + resolution:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return [(a, b) for a, b in out]


def _spans(ax, spans, scale: float, resolution: float, label: str | None, **style) -> None:
    """Shade the spans across the whole height as one artist (not one patch each: a run of
    10,000 firings drew 40,000 patches, 105 s), x in data and y in axes units."""
    from matplotlib.collections import PolyCollection

    rects = [
        [(a / scale, 0.0), (a / scale, 1.0), (b / scale, 1.0), (b / scale, 0.0)]
        for a, b in merged_spans(spans, resolution)
    ]
    if not rects:
        return
    ax.add_collection(
        PolyCollection(rects, transform=ax.get_xaxis_transform(), lw=0, label=label, **style),
        autolim=False,
    )


def _resolution(ax_span: float) -> float:
    return ax_span * SPAN_MERGE


def _shade(ax, intervals, scale: float, span: float = 0.0) -> None:
    _spans(
        ax,
        [(a, b) for a, b, _ in intervals],
        scale,
        _resolution(span),
        "firing",
        color=FIRING_COLOR,
        alpha=0.35,
    )


def eclipse_intervals(t: np.ndarray, eclipse: np.ndarray) -> list[tuple[float, float, bool]]:
    """(start, end, umbra) of the stretches of rows in the Earth's shadow (eclipse > 0), one per
    stretch of penumbra or umbra, from row to row."""
    t, e = np.asarray(t), np.asarray(eclipse)
    kind = np.where(e >= 1.0, 2, np.where(e > 0.0, 1, 0))
    out, k = [], 0
    while k < len(t):
        j = k
        while j + 1 < len(t) and kind[j + 1] == kind[k]:
            j += 1
        if kind[k] > 0:
            out.append((float(t[k]), float(t[min(j + 1, len(t) - 1)]), bool(kind[k] == 2)))
        k = j + 1
    return out


def _shade_eclipse(ax, intervals, scale: float, span: float = 0.0) -> None:
    for umbra, alpha in ((False, 0.08), (True, 0.18)):
        _spans(
            ax,
            [(a, b) for a, b, u in intervals if u == umbra],
            scale,
            _resolution(span),
            "umbra" if umbra else "penumbra",
            color="#303030",
            alpha=alpha,
        )


def _label_firings(ax, intervals, scale: float) -> None:
    """Thruster numbers above the shaded spans of the top panel (merged when they coincide)."""
    groups: dict[tuple[float, float], list[int]] = {}
    for a, b, tid in intervals:
        groups.setdefault((a, b), []).append(tid)
    if len(groups) > 12:
        return
    for (a, b), ids in groups.items():
        ax.annotate(
            "Th" + "+".join(map(str, sorted(ids))),
            xy=((a + b) / 2 / scale, 1.0),
            xycoords=("data", "axes fraction"),
            xytext=(0, 2),
            textcoords="offset points",
            ha="center",
            va="bottom",
            fontsize=7,
            color="#9c4a00",
        )


def _scale_of(unit: str) -> float:
    return {"s": 1.0, "min": 60.0, "h": 3600.0, "days": 86400.0}[unit]


def _save(fig: Figure, path: str | Path) -> Path:
    """Render, then write atomically: `path` is either the whole image or untouched."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    out = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(buf.getbuffer())
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return out


def _title(fig: Figure, text: str, fontsize: float) -> None:
    # Plain text: a name like `bad $\frac{$` must not reach the mathtext parser.
    fig.suptitle(text, fontsize=fontsize, usetex=False, parse_math=False)


def _new_figure(rows: int, apart: int = 0) -> tuple[Figure, list]:
    """`rows` panels sharing the time axis, then `apart` panels with axes of their own."""
    fig = Figure(figsize=(10, 2.6 * (rows + apart)), dpi=110, layout="constrained")
    FigureCanvasAgg(fig)
    if not apart:
        return fig, list(np.atleast_1d(fig.subplots(rows, 1, sharex=True)))
    grid = fig.add_gridspec(rows + apart, 1)
    first = fig.add_subplot(grid[0])
    axes = [first] + [fig.add_subplot(grid[k], sharex=first) for k in range(1, rows)]
    for a in axes[:-1]:
        a.tick_params(labelbottom=False)
    return fig, axes + [fig.add_subplot(grid[rows + k]) for k in range(apart)]


def _plot_triplet(ax, t, series, labels, ylabel, sl) -> None:
    # Distinct dashes too: equal series (pitch and yaw after thruster 1) stay visible.
    styles = (("#1f77b4", "-"), ("#2ca02c", "--"), ("#d62728", ":"))
    for y, lab, (color, ls) in zip(series, labels, styles):
        ax.plot(t[sl], np.asarray(y)[sl], lw=1.4, ls=ls, label=lab, color=color)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8, ncols=4)


def is_controlled(result) -> bool:
    """A run under `control:` has its columns (docs/control.md) and their panels."""
    return (
        all(k in result.columns for k in CONTROL_COLUMNS) and result.control_summary() is not None
    )


def _plot_control(torque_ax, error_ax, t, c) -> None:
    """The torque command held over each period, and the attitude error to the mode's target."""
    tau = [np.asarray(c[f"torque_cmd_{a}_N_m"]) for a in "xyz"]
    top = float(np.nanmax(np.abs(tau), initial=0.0))
    scale, unit = (1e-3, "mN·m") if 0 < top < 0.1 else (1.0, "N·m")
    _plot_triplet(
        torque_ax,
        t,
        [x / scale for x in tau],
        ["τx", "τy", "τz"],
        f"commanded torque\n({unit})",
        slice(None),
    )
    for line in torque_ax.lines:
        line.set_drawstyle("steps-post")  # held over the control period
    err = np.asarray(c["attitude_error_deg"], float)
    positive = err[np.isfinite(err) & (err > 0)]
    error_ax.plot(t, np.where(err > 0, err, np.nan), lw=1.2, color="#264653")
    error_ax.set_yscale("log")
    if len(positive):
        # Below a millionth of the largest error is rounding (the error starts at 0 on a target).
        error_ax.set_ylim(bottom=max(positive.min(), positive.max() * 1e-6))
    else:
        error_ax.text(
            0.5,
            0.5,
            "no target (detumbling)",
            transform=error_ax.transAxes,
            ha="center",
            color="#6c757d",
        )
    error_ax.set_ylabel("attitude error\n(deg, log)")


def _mark_modes(axes, result, scale: float) -> None:
    """A line where each mode starts, named on the first panel."""
    s = result.scenario
    for m in s.control.modes:
        if m.at_s > s.duration_s:
            continue
        for a in axes:
            a.axvline(m.at_s / scale, color="#6c757d", lw=0.9, ls="-.")
        axes[0].annotate(
            m.mode,
            xy=(m.at_s / scale, 1.0),
            xycoords=("data", "axes fraction"),
            xytext=(3, -10),
            textcoords="offset points",
            fontsize=7,
            color="#495057",
        )


def _plot_valves(ax, control: dict) -> None:
    """Per thruster: valve on-time (bars) and pulses (above each bar)."""
    ids = list(control["on_time_s"])
    on = [control["on_time_s"][i] for i in ids]
    bars = ax.bar(ids, on, color="#2a9d8f")
    ax.bar_label(bars, [f"{control['pulses'][i]} pulses" for i in ids], fontsize=7, padding=2)
    ax.set_title(
        f"valves: {sum(control['pulses'].values())} pulses, {sum(on):.4g} s on in all", fontsize=9
    )
    ax.set_xlabel("thruster")
    ax.set_ylabel("valve on-time (s)")
    ax.margins(y=0.15)
    ax.grid(True, axis="y", alpha=0.3)


def render_report(result, path: str | Path) -> Path:
    """Rates (deg/s), roll/pitch/yaw (deg), radius and speed change against time; under
    control, also the commanded torque, the attitude error with the mode changes, and each
    thruster's on-time and pulses."""
    # Decimate before any arithmetic: a day at 0.1 s is 864 001 rows, the figure needs a few
    # thousand, and every derived full-length array would be another 7 MB.
    sl = _decimate(len(result.columns["t_s"]))
    c = {k: np.asarray(v)[sl] for k, v in result.columns.items()}
    sl = slice(None)
    t, unit = _time_axis(c["t_s"])
    scale = _scale_of(unit)
    intervals = firing_intervals(result)
    controlled = is_controlled(result)
    fig, ax = _new_figure(6 if controlled else 4, apart=1 if controlled else 0)
    timed = ax[:6] if controlled else ax

    rates = [np.degrees(c[k]) for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s")]
    _plot_triplet(
        ax[0],
        t,
        rates,
        ["ωx (roll axis)", "ωy (pitch axis)", "ωz (yaw axis)"],
        "body rate (deg/s)",
        sl,
    )
    _plot_triplet(
        ax[1],
        t,
        [c["roll_deg"], c["pitch_deg"], c["yaw_deg"]],
        ["roll", "pitch", "yaw"],
        "angle to LVLH (deg)",
        sl,
    )
    if controlled:
        _plot_control(ax[2], ax[3], t, c)
        _plot_valves(ax[6], result.control_summary())
        _mark_modes(ax[2:4], result, scale)

    r = np.asarray(c["radius_m"])
    v = np.asarray(c["speed_m_s"])
    radius_ax, speed_ax = timed[-2], timed[-1]
    radius_ax.plot(t[sl], (r - r[0])[sl], lw=1.2, color="#6a3d9a")
    radius_ax.set_ylabel(f"radius − {r[0] / 1e3:.3f} km\n(m)")
    speed_ax.plot(t[sl], (v - v[0])[sl], lw=1.2, color="#b15928")
    speed_ax.set_ylabel(f"speed − {v[0]:.4f} m/s\n(m/s)")
    shadow = eclipse_intervals(c["t_s"], c["eclipse"]) if "eclipse" in c else []
    for a in timed:
        _shade(a, intervals, scale, result.scenario.duration_s)
        _shade_eclipse(a, shadow, scale, result.scenario.duration_s)
        a.grid(True, alpha=0.3)
    _label_firings(ax[0], intervals, scale)
    timed[-1].set_xlabel(f"time ({unit})")

    s = result.summary
    f = s["final"]
    model = result.scenario.model.attitude
    _title(
        fig,
        f"{result.scenario.name} · {model} · Δv {s['delta_v_m_s']:.4g} m/s"
        + (
            f" (spent {s['delta_v_gross_m_s']:.4g})"
            if s["delta_v_gross_m_s"] > 1.0001 * s["delta_v_m_s"]
            else ""
        )
        + " · "
        f"a {f['a_m'] / 1e3:.4f} km · e {f['e']:.3g}",
        11,
    )
    return _save(fig, path)


def render_comparison(comparison, path: str | Path) -> Path:
    """The thesis's section 4.5.2 plots: `other − reference` for rates, angles, radius, speed."""
    d = comparison.differences()
    ref_model, other_model = comparison.models
    t, unit = _time_axis(d["t_s"])
    scale = _scale_of(unit)
    sl = _decimate(len(t))
    intervals = firing_intervals(comparison.reference)
    fig, ax = _new_figure(4)
    _plot_triplet(
        ax[0],
        t,
        [d["wx_deg_s"], d["wy_deg_s"], d["wz_deg_s"]],
        ["Δωx", "Δωy", "Δωz"],
        "rate difference\n(deg/s)",
        sl,
    )
    _plot_triplet(
        ax[1],
        t,
        [d["roll_deg"], d["pitch_deg"], d["yaw_deg"]],
        ["Δroll", "Δpitch", "Δyaw"],
        "angle difference\n(deg)",
        sl,
    )
    ax[2].plot(t[sl], d["radius_m"][sl], lw=1.2, color="#6a3d9a")
    ax[2].set_ylabel("radius difference\n(m)")
    ax[3].plot(t[sl], d["speed_m_s"][sl], lw=1.2, color="#b15928")
    ax[3].set_ylabel("speed difference\n(m/s)")
    for a in ax:
        _shade(a, intervals, scale, comparison.reference.scenario.duration_s)
        a.grid(True, alpha=0.3)
    _label_firings(ax[0], intervals, scale)
    ax[-1].set_xlabel(f"time ({unit})")
    m = comparison.max_abs()
    _title(
        fig,
        f"{comparison.reference.scenario.name}: {other_model} − {ref_model} · "
        f"max |Δroll| {m['roll_deg']:.3g}°, |Δpitch| {m['pitch_deg']:.3g}°, |Δyaw| {m['yaw_deg']:.3g}°, "
        f"|Δr| {m['radius_m']:.3g} m",
        10,
    )
    return _save(fig, path)


PANELS = ("rates", "angles", "orbit", "control")


def panel_figure(result, kind: str) -> Figure:
    """One group of report.png's panels as a Figure of its own (`Result.plot`): "rates",
    "angles", "orbit" (radius and speed change) or "control" (commanded torque and attitude
    error, for a run under `control:`). Drawn by the report's own functions, firings shaded."""
    if kind not in PANELS:
        raise ValueError(f"kind: must be one of {', '.join(PANELS)} (got {kind!r})")
    if kind == "control" and not is_controlled(result):
        raise ValueError("kind: 'control' needs a run under control: (docs/control.md)")
    sl = _decimate(len(result.columns["t_s"]))
    c = {k: np.asarray(v)[sl] for k, v in result.columns.items()}
    t, unit = _time_axis(c["t_s"])
    scale = _scale_of(unit)
    every = slice(None)
    fig, ax = _new_figure(1 if kind in ("rates", "angles") else 2)
    if kind == "rates":
        rates = [np.degrees(c[k]) for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s")]
        _plot_triplet(
            ax[0],
            t,
            rates,
            ["ωx (roll axis)", "ωy (pitch axis)", "ωz (yaw axis)"],
            "body rate (deg/s)",
            every,
        )
    elif kind == "angles":
        _plot_triplet(
            ax[0],
            t,
            [c["roll_deg"], c["pitch_deg"], c["yaw_deg"]],
            ["roll", "pitch", "yaw"],
            "angle to LVLH (deg)",
            every,
        )
    elif kind == "orbit":
        r, v = np.asarray(c["radius_m"]), np.asarray(c["speed_m_s"])
        ax[0].plot(t, r - r[0], lw=1.2, color="#6a3d9a")
        ax[0].set_ylabel(f"radius − {r[0] / 1e3:.3f} km\n(m)")
        ax[1].plot(t, v - v[0], lw=1.2, color="#b15928")
        ax[1].set_ylabel(f"speed − {v[0]:.4f} m/s\n(m/s)")
    else:
        _plot_control(ax[0], ax[1], t, c)
        _mark_modes(ax, result, scale)
    intervals = firing_intervals(result)
    for a in ax:
        _shade(a, intervals, scale, result.scenario.duration_s)
        a.grid(True, alpha=0.3)
    _label_firings(ax[0], intervals, scale)
    ax[-1].set_xlabel(f"time ({unit})")
    _title(fig, f"{result.scenario.name} · {result.scenario.model.attitude} · {kind}", 11)
    return fig

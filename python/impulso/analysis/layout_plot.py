"""layout.png: the attainable torque set in 3D beside the largest pure torque per body axis,
nominal and with each thruster stuck off (docs/layouts.md). matplotlib's object API on an Agg
canvas, as results/plots.py draws, so figures can be drawn from several threads at once."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from impulso.analysis.layout import LayoutReport
from impulso.engine.layout import AXES, TOL, plane_normals
from impulso.results.plots import _save, _title


def _ring(p: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """The points of one convex polygon, in order about `normal`."""
    centre = p.mean(axis=0)
    e1 = p[np.argmax(np.linalg.norm(p - centre, axis=1))] - centre
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(normal, e1)
    return p[np.argsort(np.arctan2((p - centre) @ e2, (p - centre) @ e1))]


def facets(vertices: np.ndarray, generators: np.ndarray) -> list[np.ndarray]:
    """The facets of a full-rank zonotope as polygons, corners in order. Its facet normals are
    the normals of the planes its generators span in pairs (layout.plane_normals); the facet
    on the side of `n` holds the vertices where `n · x` is largest."""
    scale = float(np.abs(vertices).max(initial=0.0)) or 1.0
    polys = []
    for n in plane_normals(generators):
        for side in (n, -n):
            h = vertices @ side
            p = vertices[h >= h.max() - TOL * scale]
            if len(p) >= 3:
                polys.append(_ring(p, side))
    return polys


def _draw_set(ax, report: LayoutReport, scale: float, unit: str) -> None:
    t = report.torque
    v = t.vertices / scale
    if t.rank == 3:
        polys = facets(v, report.layout.tau_b / scale)
        ax.add_collection3d(
            Poly3DCollection(polys, facecolor="#8ecae6", edgecolor="#023047", lw=0.6, alpha=0.45)
        )
    elif t.rank == 2:
        # A zonogon: every vertex is a corner of the polygon, in order about the plane's normal.
        normal = np.linalg.svd(v - v.mean(axis=0))[2][2]
        ax.add_collection3d(
            Poly3DCollection(
                [_ring(v, normal)], facecolor="#8ecae6", edgecolor="#023047", alpha=0.45
            )
        )
    elif t.rank == 1:
        ax.plot(*v.T, color="#023047", lw=2)
    ax.scatter(*v.T, s=6, color="#023047")
    reach = max(float(np.abs(v).max(initial=0.0)), 1e-12)
    for a, color in zip(("x", "y", "z"), ("#d62728", "#2ca02c", "#1f77b4")):
        e = np.eye(3)["xyz".index(a)]
        ax.plot(*np.array([-e, e]).T * reach * 1.25, color=color, lw=0.8, ls="--")
        for sign in "+-":
            m = t.max_along[sign + a] / scale * (1 if sign == "+" else -1)
            ax.scatter(*(e * m), color=color, s=22, depthshade=False)
        ax.text(*(e * reach * 1.35), f"τ{a}", color=color)
    ax.set(xlim=(-reach, reach), ylim=(-reach, reach), zlim=(-reach, reach))
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel(f"τx ({unit})")
    ax.set_ylabel(f"τy ({unit})")
    ax.set_zlabel(f"τz ({unit})")
    ax.set_title("attainable torque (dots: largest pure torque per axis)", fontsize=9)


def _draw_bars(ax, report: LayoutReport, scale: float, unit: str) -> None:
    rows = [("nominal", report.torque.max_along)] + [
        (f"{o.thruster} off", o.torque_max) for o in report.stuck_off
    ]
    x = np.arange(len(AXES))
    width = 0.85 / len(rows)
    colors = ["#023047"] + [f"C{k % 10}" for k in range(len(rows) - 1)]
    for k, ((label, most), color) in enumerate(zip(rows, colors)):
        ax.bar(
            x + (k - (len(rows) - 1) / 2) * width,
            [most[a] / scale for a in AXES],
            width,
            label=label,
            color=color,
            alpha=1.0 if k == 0 else 0.8,
        )
    ax.set_xticks(x, AXES)
    ax.set_ylabel(f"largest pure torque ({unit})")
    ax.set_title("per body axis: nominal and with each thruster stuck off", fontsize=9)
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=7, ncols=min(5, len(rows)), loc="upper center", bbox_to_anchor=(0.5, -0.08))


def render_layout(report: LayoutReport, path: str | Path, dpi: int = 110) -> Path:
    # Torques of micro-thrusters are mN·m: plot in the unit that keeps the numbers readable.
    top = max(report.torque.max_along.values(), default=0.0)
    scale, unit = next(
        ((s, u) for s, u in ((1e-6, "µN·m"), (1e-3, "mN·m")) if 0 < top < 100 * s), (1.0, "N·m")
    )
    fig = Figure(figsize=(12, 5.4), dpi=dpi, layout="constrained")
    FigureCanvasAgg(fig)
    _draw_set(fig.add_subplot(1, 2, 1, projection="3d"), report, scale, unit)
    _draw_bars(fig.add_subplot(1, 2, 2), report, scale, unit)
    verdict = "3-axis controllable" if report.controllable else "not 3-axis controllable"
    _title(
        fig,
        f"{report.name} · {report.layout.n} thrusters · {verdict} · torque in every direction "
        f"{report.torque.inscribed_radius / scale:.3g} {unit}",
        11,
    )
    return _save(fig, path)

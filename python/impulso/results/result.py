"""What a run returns: the time series (docs/scenario.md, "Results"), the summary, and the files.

`Result.summary` is the content of `summary.json`: the final osculating state, the propellant
and impulse, the corrected post-impulse orbit (docs/models.md) as a cross-check from the accumulated Δv, solver statistics, the resolved
scenario and provenance (versions, hashes).
"""

from __future__ import annotations

import hashlib
import json
import math
from datetime import datetime, timezone
from functools import cache, cached_property
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa

from impulso.constants import MU_EARTH, R_EARTH
from impulso.results.elements import row_elements, row_state

# The rest of impulso is imported in the methods that use it: the façade imports simulate, which
# imports this module, and `import impulso` stays light (`impulso --version`); plots is matplotlib.

COLUMNS = (
    "t_s",
    "x_m", "y_m", "z_m",
    "vx_m_s", "vy_m_s", "vz_m_s",
    "qw", "qx", "qy", "qz",
    "wx_rad_s", "wy_rad_s", "wz_rad_s",
    "roll_deg", "pitch_deg", "yaw_deg",
    "mass_kg", "radius_m", "altitude_m", "speed_m_s",
    "a_m", "e", "i_deg",
    "lat_deg", "lon_deg", "height_m",
    "thrusters_on",
)  # fmt: skip
# Added after those by a run under `control` (docs/control.md).
CONTROL_COLUMNS = (
    "torque_cmd_x_N_m", "torque_cmd_y_N_m", "torque_cmd_z_N_m", "attitude_error_deg", "mode", "rate_error_deg_s",
    "torque_given_x_N_m", "torque_given_y_N_m", "torque_given_z_N_m", "force_given_x_N", "force_given_y_N",
    "force_given_z_N",
)  # fmt: skip


def _figure_html(draw) -> str:
    """A figure drawn by `draw(path)` as an inline PNG (a notebook shows it under the table)."""
    import base64
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "figure.png"
        draw(path)
        data = base64.b64encode(path.read_bytes()).decode("ascii")
    return f"<img alt='report' style='max-width:100%' src='data:image/png;base64,{data}'/>"


# The summary lists at most this many shadow passages (a month in low orbit has about 460).
MAX_ECLIPSE_INTERVALS = 1000


def _merge_touching(intervals: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Penumbra, umbra, penumbra: one passage."""
    out: list[tuple[float, float]] = []
    for a, b in intervals:
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


# Rows per Parquet row group (64 Ki rows of 224 bytes: about 15 MB before compression).
PARQUET_ROW_GROUP = 65536


def _arrow_view(values: np.ndarray, name: str) -> pa.Array:
    """A pyarrow array over a numpy column's buffer: `pa.array` would copy a float column."""
    dtype = np.uint64 if name == "thrusters_on" else np.float64
    arr = np.ascontiguousarray(values, dtype=dtype)
    kind = pa.uint64() if name == "thrusters_on" else pa.float64()
    return pa.Array.from_buffers(kind, len(arr), [None, pa.py_buffer(arr)])


@cache
def _version() -> str:
    # Reading the installed metadata costs more than a whole small run: once per process.
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("impulso")
    except PackageNotFoundError:
        return "0+unknown"


def jsonable(x: Any) -> Any:
    """numpy scalars to Python, non-finite floats to None (JSON has no NaN or infinity)."""
    t = type(x)  # exact types first: a summary is mostly plain floats, dicts and lists
    if t is float:
        return x if math.isfinite(x) else None
    if t is dict:
        return {k: jsonable(v) for k, v in x.items()}
    if t is list or t is tuple:
        return [jsonable(v) for v in x]
    if x is None or t is str or t is int or t is bool:
        return x
    if isinstance(x, dict):
        return {k: jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return jsonable(x.tolist())
    if isinstance(x, (np.bool_, bool)):
        return bool(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x) if math.isfinite(x) else None
    return x


def _cross(a, b) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _norm3(v) -> float | None:
    """|v| of a 3-vector (None stays None)."""
    return None if v is None else math.sqrt(sum(float(x) * float(x) for x in v))


def in_plane_impulse(r0, v0, dv) -> tuple[float, float, float]:
    """(in-plane |Δv|, out-of-plane Δv, χ): χ from the initial velocity toward the outward radial.

    Plain floats: on 3-vectors numpy's call overhead is most of the cost."""
    r0, v0, dv = (tuple(map(float, x)) for x in (r0, v0, dv))
    h = _cross(r0, v0)
    hn = math.sqrt(_dot(h, h))
    n = tuple(x / hn for x in h)
    out = _dot(dv, n)
    dv_in = tuple(d - out * k for d, k in zip(dv, n))
    vn = math.sqrt(_dot(v0, v0))
    vhat = tuple(x / vn for x in v0)
    radial = _cross(vhat, n)  # in the plane, perpendicular to v, away from the Earth
    mag = math.sqrt(_dot(dv_in, dv_in))
    chi = math.atan2(_dot(dv_in, radial), _dot(dv_in, vhat)) if mag > 0 else 0.0
    return mag, out, chi


class Result:
    """One run: `scenario` (resolved), `problem` (compiled), `columns` (numpy), `stats` (solver)."""

    def __init__(self, scenario, problem: dict, columns: dict[str, np.ndarray], stats: dict):
        missing = [c for c in COLUMNS if c not in columns]
        if missing:
            raise ValueError(f"the core returned no column(s) {', '.join(missing)}")
        self.scenario = scenario
        self.problem = problem
        self.columns = columns
        self.stats = dict(stats)

    def __repr__(self) -> str:
        return f"<Result {self.scenario.name!r}: {len(self)} rows, {self.stats.get('method')}>"

    def _repr_html_(self) -> str:
        """In a notebook: the command line's summary table (impulso.results.summary_rows)."""
        from html import escape

        from impulso.results.summary_rows import summary_rows, title

        body = "".join(
            f"<tr><td>{escape(k)}</td><td style='text-align:right'>{escape(v)}</td></tr>"
            for k, v in summary_rows(self)
        )
        return (
            f"<table><caption>{escape(title(self))}</caption><thead><tr><th>quantity</th><th>value</th></tr></thead>"
            f"<tbody>{body}</tbody></table>" + _figure_html(lambda path: self.save_report(path))
        )

    def save_report(self, path: str | Path) -> Path:
        """report.png alone (rates, angles, radius and speed; the control panels under control)."""
        from impulso.results.plots import render_report

        return render_report(self, path)

    def __len__(self) -> int:
        return len(self.columns["t_s"])

    def __getitem__(self, column: str) -> np.ndarray:
        return self.columns[column]

    @cached_property
    def timeseries(self) -> pa.Table:
        """The columns as a pyarrow table over the same memory (no copy of the core's arrays)."""
        known = set(COLUMNS) | set(CONTROL_COLUMNS)
        # The environment's columns (docs/environment.md, "Outputs") follow, in the core's order.
        names = (
            list(COLUMNS)
            + [c for c in CONTROL_COLUMNS if c in self.columns]
            + [c for c in self.columns if c not in known]
        )
        return pa.Table.from_arrays([_arrow_view(self.columns[c], c) for c in names], names=names)

    def to_pandas(self):
        """The time series as a pandas DataFrame, converted from `timeseries`
        (`pip install 'impulso[pandas]'`)."""
        from impulso.extras import import_extra

        import_extra("pandas", "pandas")
        return self.timeseries.to_pandas()

    def to_polars(self):
        """The time series as a polars DataFrame (`pip install 'impulso[polars]'`)."""
        from impulso.extras import import_extra

        return import_extra("polars", "polars").from_arrow(self.timeseries)

    def to_xarray(self):
        """The time series as an xarray Dataset indexed by `t_s`, each variable's unit (parsed
        from its column name's suffix, docs/scenario.md "Results") in its `units` attribute
        (`pip install 'impulso[xarray]'`)."""
        from impulso.extras import import_extra
        from impulso.results.column_units import column_attrs

        xr = import_extra("xarray", "xarray")
        names = self.timeseries.column_names
        t = np.asarray(self.columns["t_s"])
        data = {
            c: ("t_s", np.asarray(self.columns[c]), column_attrs(c)) for c in names if c != "t_s"
        }
        return xr.Dataset(
            data,
            coords={"t_s": ("t_s", t, column_attrs("t_s"))},
            attrs={"scenario": self.scenario.name},
        )

    def plot(self, kind: str = "rates"):
        """One panel group of report.png as a matplotlib Figure: "rates", "angles", "orbit"
        (radius and speed change) or "control" (commanded torque and attitude error)."""
        from impulso.results.plots import panel_figure

        return panel_figure(self, kind)

    # ------------------------------------------------------------ states and elements

    def _body(self) -> tuple[float, float]:
        """The central body's μ and radius, as the run had them."""
        body = self.problem.get("body", {})
        return body.get("mu", MU_EARTH), body.get("radius", R_EARTH)

    def state(self, k: int = -1) -> tuple[list[float], list[float]]:
        """Row k's position (m) and velocity (m/s), ECI: the last row by default."""
        return row_state(self.columns, k)

    def elements(self, k: int = -1) -> dict:
        """Row k's osculating elements about the run's body (results/elements.py: a, e, i,
        raan, argp, nu in radians, apoapsis, periapsis, period, ...)."""
        return row_elements(self.columns, k, self._body()[0])

    # ------------------------------------------------------------ summary

    def final_state(self) -> dict:
        row = {
            c: (int(self.columns[c][-1]) if c == "thrusters_on" else float(self.columns[c][-1]))
            for c in COLUMNS
        }
        radius = self._body()[1]
        el = self.elements(-1)
        row.update(
            raan_deg=math.degrees(el["raan"]),
            argp_deg=math.degrees(el["argp"]),
            nu_deg=math.degrees(el["nu"]),
            arg_latitude_deg=math.degrees(el["arg_latitude"]),
            true_longitude_deg=math.degrees(el["true_longitude"]),
            apogee_altitude_m=el["apoapsis"] - radius,
            perigee_altitude_m=el["periapsis"] - radius,
            period_s=el["period"],
            p_m=el["p"],
            energy_J_kg=el["energy"],
            orbit_kind=el["kind"],
            circular=bool(el["circular"]),
            equatorial=bool(el["equatorial"]),
        )
        return row

    def analytic(self) -> dict:
        """The corrected post-impulse orbit (docs/models.md) from the accumulated Δv, as if it were one impulse at t = 0."""
        from impulso.engine.maneuver import post_impulse_orbit

        r0 = [float(x) for x in self.problem["r_eci"]]
        v0 = [float(x) for x in self.problem["v_eci"]]
        dv = [float(x) for x in self.stats.get("delta_v_eci_m_s", [0.0, 0.0, 0.0])]
        mu = self.problem.get("body", {}).get("mu", MU_EARTH)
        radius = self.problem.get("body", {}).get("radius", R_EARTH)
        mag, out_of_plane, chi = in_plane_impulse(r0, v0, dv)
        orbit = post_impulse_orbit(
            math.sqrt(_dot(r0, r0)),
            mag,
            chi,
            v0_m_s=math.sqrt(_dot(v0, v0)),
            mu=mu,
            body_radius_m=radius,
        )
        d = orbit.to_dict()
        d.update(
            delta_v_eci_m_s=dv,
            delta_v_in_plane_m_s=mag,
            delta_v_out_of_plane_m_s=out_of_plane,
            assumes="one impulse at the initial state, on a circular orbit, in its plane",
        )
        return d

    def mean_elements(self) -> dict | None:
        """With zonal harmonics on, the mean semi-major axis at the start and the end: the
        osculating one swings by kilometres twice a revolution under J2 (docs/models.md, "Mean
        elements"), which hides what a burn did; the mean one, the osculating a averaged over two
        revolutions of the unforced zonal motion from each state, shows it (to millimetres over a
        day of zonal gravity: crates/impulso-core/tests/validation/mean_elements.rs)."""
        degree = int(self.problem.get("zonal_degree", 0))
        if degree < 2:
            return None
        from impulso.native import core

        mu, radius = self._body()
        j = list(self.problem.get("body", {}).get("j") or core().J_EARTH)

        def mean_a(k: int) -> float:
            return core().mean_semi_major_axis(mu, radius, j, degree, *self.state(k))

        a0, a1 = mean_a(0), mean_a(len(self) - 1)
        if not (math.isfinite(a0) and math.isfinite(a1)):
            return None  # an escape, or an orbit that meets the surface within two revolutions
        return {
            "theory": "the osculating a averaged over two revolutions of the unforced motion in "
            + ("J2" if degree == 2 else f"J2..J{degree}"),
            "initial_a_m": a0,
            "final_a_m": a1,
            "delta_a_m": a1 - a0,
        }

    def control_summary(self) -> dict | None:
        """With `control:`, what the controller did: pulses and on-time per thruster (numbered
        as in the scenario), the attitude error at the last tick of a hold, and the periods a
        solver left to its fallback (the allocation's simplex to Clarabel, MPC to the PD law)."""
        c = self.stats.get("control")
        if c is None:
            return None
        ids = self.scenario.thrusters.ids()
        burns = [m for m in self.scenario.control.modes if m.mode == "burn"]
        return {
            "pulses": {str(i): int(n) for i, n in zip(ids, c["pulses"])},
            "on_time_s": {str(i): float(t) for i, t in zip(ids, c["on_time_s"])},
            "last_attitude_error_deg": float(c["last_attitude_error_deg"]),
            # The burns the run reached, with the Δv each asked and gave along its axis (as
            # the controller counts it: the table's thrust over the current mass).
            "burns": [
                {"at_s": m.at_s, "dv_m_s": m.dv_m_s, "given_m_s": float(g)}
                for m, g in zip(burns, c["burn_dv_m_s"])
            ],
            "pointing": self._pointing(),
            # law: external: the periods exchanged with the flight software, and those late.
            **({"external": dict(c["external"])} if c.get("external") else {}),
            "solver_fallbacks": int(c["solver_fallbacks"]),
        }

    def _pointing(self) -> list[dict]:
        """Per mode with a target, over the rows of its span: the attitude error's RMS, 95th
        percentile, largest and last, deg (the slew into it included)."""
        modes = self.scenario.control.modes
        t = np.asarray(self.columns["t_s"])
        err = np.asarray(self.columns["attitude_error_deg"])
        out = []
        for k, m in enumerate(modes):
            until = modes[k + 1].at_s if k + 1 < len(modes) else float("inf")
            e = err[(t >= m.at_s) & (t < until)]
            e = e[np.isfinite(e)]
            if m.mode == "detumble" or not len(e):
                continue
            out.append(
                {
                    "mode": m.mode,
                    "at_s": m.at_s,
                    "rms_deg": float(np.sqrt(np.mean(e**2))),
                    "p95_deg": float(np.percentile(e, 95)),
                    "max_deg": float(e.max()),
                    "last_deg": float(e[-1]),
                }
            )
        return out

    def environment_summary(self) -> dict | None:
        """With the real environment: the time in shadow, the density and field met, the reentry."""
        c = self.columns
        if self.problem.get("environment") is None:
            return None
        out: dict = {"reentry_s": self.stats.get("reentry_s")}
        t = c["t_s"]
        if "eclipse" in c and len(t) > 1:
            from impulso.results.plots import eclipse_intervals

            e = np.asarray(c["eclipse"])
            # Entry and exit of each passage through the shadow (penumbra or umbra), to the row.
            passages = _merge_touching([(a, b) for a, b, _ in eclipse_intervals(t, e)])
            out["eclipse"] = {
                "fraction": float(np.trapezoid(e, t) / (t[-1] - t[0])),
                "umbra_fraction": float(np.trapezoid((e >= 1.0).astype(float), t) / (t[-1] - t[0])),
                "passages": len(passages),
                "intervals_s": [[a, b] for a, b in passages[:MAX_ECLIPSE_INTERVALS]],
            }
        if "density_kg_m3" in c:
            d = np.asarray(c["density_kg_m3"])
            out["density_kg_m3"] = {
                "min": float(d.min()),
                "max": float(d.max()),
                "mean": float(d.mean()),
            }
        if "b_x_T" in c:
            b = np.sqrt(
                np.asarray(c["b_x_T"]) ** 2
                + np.asarray(c["b_y_T"]) ** 2
                + np.asarray(c["b_z_T"]) ** 2
            )
            out["b_T"] = {"min": float(b.min()), "max": float(b.max())}
        return out

    @cached_property
    def summary(self) -> dict:
        st = self.stats
        return jsonable(
            {
                "name": self.scenario.name,
                "final": self.final_state(),
                "mean": self.mean_elements(),
                "control": self.control_summary(),
                "environment": self.environment_summary(),
                # net: what moved the orbit; gross: what the thrusters spent, summed over them
                "delta_v_m_s": _norm3(st.get("delta_v_eci_m_s")),
                "delta_v_gross_m_s": st.get("delta_v_m_s"),
                "delta_v_eci_m_s": st.get("delta_v_eci_m_s"),
                "impulse_N_s": st.get("impulse_N_s"),
                "propellant_kg": st.get("propellant_kg"),
                "analytic": self.analytic(),
                "solver": {
                    k: st.get(k)
                    for k in ("method", "steps", "rejected", "evaluations", "wall_time_s")
                },
                "warnings": _run_warnings(st),
                "rows": len(self),
                "scenario": self.scenario.to_dict(),
                "provenance": self.provenance(),
            }
        )

    def warnings(self) -> list:
        """What the run found worth a word (impulso.results.run_warnings), each naming its field."""
        from impulso.results.run_warnings import run_warnings

        return run_warnings(self.stats)

    def provenance(self) -> dict:
        from impulso.native import core
        from impulso.scenario.io import canonical_json

        try:  # a compiled problem is plain JSON data already
            problem_json = canonical_json(self.problem)
        except (TypeError, ValueError):
            problem_json = canonical_json(jsonable(self.problem))
        return {
            "impulso_version": _version(),
            "core_version": getattr(core(), "__version__", "unknown"),
            "scenario_sha256": self.scenario.sha256(),
            "problem_sha256": hashlib.sha256(problem_json.encode()).hexdigest(),
            "created_utc": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        }

    # ------------------------------------------------------------ files

    def save(
        self, directory: str | Path, *, csv: bool = False, report: bool = True
    ) -> dict[str, Path]:
        """Write timeseries.parquet (+ .csv), summary.json and report.png; return their paths.

        All or nothing: every file is written under a temporary name (`.NAME.tmp.EXT`) and
        renamed only once all of them are complete, so a failure (a full disk, a figure that
        cannot be drawn) leaves no half of a result beside an older one."""
        import pyarrow.parquet as pq

        d = Path(directory)
        d.mkdir(parents=True, exist_ok=True)
        paths = {"timeseries": d / "timeseries.parquet", "summary": d / "summary.json"}
        if csv:
            paths["csv"] = d / "timeseries.csv"
        if report:
            paths["report"] = d / "report.png"
        staged = {k: p.with_name(f".{p.stem}.tmp{p.suffix}") for k, p in paths.items()}
        try:
            summary_text = json.dumps(self.summary, indent=2, allow_nan=False) + "\n"
            table = self.timeseries
            # Row groups of a bounded size: the writer's buffers stay small beside the table.
            # Dictionaries only where values repeat (the thruster mask): on floats they cost
            # time and make the file larger.
            with pq.ParquetWriter(
                staged["timeseries"],
                table.schema,
                compression="zstd",
                use_dictionary=["thrusters_on"],
            ) as writer:
                for start in range(0, max(len(table), 1), PARQUET_ROW_GROUP):
                    writer.write_table(table.slice(start, PARQUET_ROW_GROUP))
            if csv:
                import pyarrow.csv as pcsv

                pcsv.write_csv(table, staged["csv"])
            staged["summary"].write_text(summary_text, encoding="utf-8")
            if report:
                from impulso.results.plots import render_report

                render_report(self, staged["report"])
            for k, tmp in staged.items():
                tmp.replace(paths[k])
        except BaseException:
            for tmp in staged.values():
                tmp.unlink(missing_ok=True)
            raise
        return paths

    def export(self, fmt: str, path: str | Path) -> Path:
        """Write the run as `fmt`: "oem" or "aem" (CCSDS, KVN) or "czml" (docs/exports.md)."""
        from impulso.results.exports import export

        return export(self, fmt, path)


def _wrap_deg(x: np.ndarray) -> np.ndarray:
    return (x + 180.0) % 360.0 - 180.0


class Comparison:
    """The same scenario under two attitude models; differences are `other − reference`."""

    def __init__(self, reference: Result, other: Result):
        if len(reference) != len(other):
            raise ValueError("the two runs have different output times")
        self.reference = reference
        self.other = other

    @property
    def models(self) -> tuple[str, str]:
        return self.reference.scenario.model.attitude, self.other.scenario.model.attitude

    def differences(self) -> dict[str, np.ndarray]:
        a, b = self.reference.columns, self.other.columns
        out = {"t_s": np.asarray(a["t_s"])}
        for c in ("wx_rad_s", "wy_rad_s", "wz_rad_s"):
            out[c.replace("_rad_s", "_deg_s")] = np.degrees(np.asarray(b[c]) - np.asarray(a[c]))
        for c in ("roll_deg", "pitch_deg", "yaw_deg"):
            out[c] = _wrap_deg(np.asarray(b[c]) - np.asarray(a[c]))
        for c in ("radius_m", "speed_m_s", "a_m", "e"):
            out[c] = np.asarray(b[c]) - np.asarray(a[c])
        return out

    def max_abs(self) -> dict[str, float]:
        return {k: float(np.max(np.abs(v))) for k, v in self.differences().items() if k != "t_s"}

    def save(
        self, directory: str | Path, *, csv: bool = False, report: bool = True
    ) -> dict[str, Path]:
        d = Path(directory)
        paths = self.reference.save(d, csv=csv, report=report)
        sub = d / f"compare-{self.models[1]}"
        for k, p in self.other.save(sub, csv=csv, report=report).items():
            paths[f"compare_{k}"] = p
        if report:
            from impulso.results.plots import render_comparison

            paths["compare_report"] = render_comparison(self, d / "compare.png")
        return paths

    def _repr_html_(self) -> str:
        """In a notebook: the largest difference of each quantity over the run."""
        from html import escape

        from impulso.results.summary_rows import comparison_rows

        ref, other = self.models
        body = "".join(
            f"<tr><td>{escape(k)}</td><td style='text-align:right'>{escape(v)}</td></tr>"
            for k, v in comparison_rows(self)
        )
        from impulso.results.plots import render_comparison

        return (
            f"<table><caption>{escape(self.reference.scenario.name)}: {escape(other)} − {escape(ref)}, largest difference "
            f"over the run</caption><thead><tr><th>quantity</th><th>max |difference|</th></tr></thead><tbody>{body}</tbody></table>"
            + _figure_html(lambda path: render_comparison(self, path))
        )


def _run_warnings(stats: dict) -> list[dict]:
    from impulso.results.run_warnings import as_json, run_warnings

    return as_json(run_warnings(stats))

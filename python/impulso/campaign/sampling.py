"""A dispersions file checked against its scenario, and the realised scenario of any sample.

`build_plan` resolves every path (named errors at load, before any work), checks each
distribution against the field it draws (a cone on a thruster's tilt, jitter on a time, a
truncation window that holds some probability). `Plan.realise(k)` is then a pure function of the
sample index: sample k of grid point p is grid value combination p (row-major in the file's
order) with the draws of the generator seeded by `SeedSequence(seed, spawn_key=(k mod samples
per point,))`. So the same seed gives the same numbers on any cluster and chunking, and every
grid point sees the same dispersions (common random numbers: differences between points are the
sweep's, not the draws').
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from pydantic import ValidationError

from impulso.campaign import paths
from impulso.campaign.dispersions import Collect, Dispersions, Target
from impulso.campaign.distributions import (
    MIN_TRUNCATED_MASS,
    Distribution,
    draw,
    draw_tilt,
    truncated_mass,
)
from impulso.campaign.errors import DispersionError
from impulso.errors import ScenarioError
from impulso.results.result import COLUMNS, CONTROL_COLUMNS
from impulso.scenario import Scenario
from impulso.scenario.issues import Rule, issues_from_pydantic

# Fields a `jitter` may shift: times.
TIME_FIELDS = ("start_s", "end_s", "at_s")
# The thruster tolerances: not fields of the scenario, but each thruster's real hardware,
# realised as thrusters.errors (thrust_pct, misalignment_deg, azimuth_deg).
THRUST = ("thrusters", "thrust_N")
TILT = ("thrusters", "misalignment_deg")
MAX_CHECK_DRAWS = 1000  # a fraction to ±3 % (4 standard errors at 50 %) in a few tenths of a second


@dataclass(frozen=True)
class Sweep:
    where: str
    leaves: tuple[paths.Leaf, ...]
    values: tuple[Any, ...]
    numeric: bool  # every value a number: a float column; otherwise a text (JSON) column


@dataclass(frozen=True)
class Draw:
    where: str
    kind: str  # "field", "firing" (a start's jitter moves the whole firing), "thrust", "tilt"
    dist: Distribution
    leaves: tuple[paths.Leaf, ...] = ()
    thrusters: tuple[int, ...] = ()

    def columns(self) -> list[str]:
        if self.kind == "thrust":
            return [f"thrusters.thrust_N[{t}]" for t in self.thrusters]
        if self.kind == "tilt":
            return [
                c
                for t in self.thrusters
                for c in (f"thrusters.misalignment_deg[{t}]", f"thrusters.azimuth_deg[{t}]")
            ]
        return [leaf.name for leaf in self.leaves]


@dataclass
class Plan:
    scenario: Scenario
    sweeps: list[Sweep]
    draws: list[Draw]
    per_point: int
    seed: int
    collect: Collect | None
    target: Target | None
    dispersions: Dispersions
    base: dict = field(init=False)

    def __post_init__(self) -> None:
        # Python objects, not JSON text: validating a sample then parses no dates (a tenth faster).
        self.base = self.scenario.model_dump()

    @property
    def points(self) -> int:
        return math.prod(len(s.values) for s in self.sweeps)

    @property
    def samples(self) -> int:
        return self.points * self.per_point

    def columns(self) -> dict[str, bool]:
        """The realised columns in order, each True when it holds numbers (False: JSON text)."""
        out: dict[str, bool] = {}
        for s in self.sweeps:
            for leaf in s.leaves:
                out[leaf.name] = s.numeric
        for d in self.draws:
            for c in d.columns():
                out[c] = True
        return out

    def realise(self, k: int) -> tuple[dict[str, Any], dict]:
        """(realised values by column, the sample's scenario data) of sample k."""
        data = self.base
        values: dict[str, Any] = {}
        point, within = divmod(k, self.per_point)
        chosen = []
        for s in reversed(self.sweeps):
            point, j = divmod(point, len(s.values))
            chosen.append(s.values[j])
        for s, v in zip(self.sweeps, reversed(chosen)):
            for leaf in s.leaves:
                data = paths.set_in(data, leaf.parts, v)
                values[leaf.name] = v if s.numeric else json.dumps(v)
        if self.draws:
            rng = np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=(within,)))
            for d in self.draws:
                data = _apply(d, data, rng, values)
        return values, data

    def scenario_of(self, k: int) -> tuple[dict[str, Any], Scenario]:
        """Sample k's realised values and its validated scenario (ScenarioError when invalid)."""
        values, data = self.realise(k)
        try:
            return values, Scenario.model_validate(data)
        except ValidationError as e:
            raise ScenarioError(issues_from_pydantic(e)) from None

    def check_draws(self, n: int = MAX_CHECK_DRAWS) -> tuple[int, int, dict[str, int]]:
        """(invalid, checked, count by first error) over the first min(n, samples) samples:
        what fraction of the campaign's draws are scenarios that cannot run."""
        from impulso.campaign.patches import Patches  # patches imports sampling

        checked = min(n, self.samples)
        step = max(1, self.samples // checked)
        reasons: dict[str, int] = {}
        bad = 0
        ks = np.arange(0, step * checked, step)
        fast = Patches.of(self)
        if (
            fast is not None
        ):  # the samples it accepts are valid: only the others need the full check
            ks = ks[~fast.realise(ks)[1]]
        for k in ks.tolist():
            try:
                self.scenario_of(k)
            except ScenarioError as e:
                bad += 1
                reasons[str(e.issues[0])] = reasons.get(str(e.issues[0]), 0) + 1
        return bad, checked, reasons


def _apply(d: Draw, data: dict, rng: np.random.Generator, values: dict[str, Any]) -> dict:
    if d.kind in ("thrust", "tilt"):
        errors = {e["thruster"]: dict(e) for e in data["thrusters"]["errors"]}
        for tid in d.thrusters:
            e = errors.setdefault(tid, {"thruster": tid})
            if d.kind == "thrust":
                table = table_thrust(data, tid)
                x = draw(d.dist, table * (1.0 + e.get("thrust_pct", 0.0) / 100.0), rng)
                e["thrust_pct"] = (x / table - 1.0) * 100.0
                values[f"thrusters.thrust_N[{tid}]"] = x
            else:
                e["misalignment_deg"], e["azimuth_deg"] = draw_tilt(d.dist, rng)
                values[f"thrusters.misalignment_deg[{tid}]"] = e["misalignment_deg"]
                values[f"thrusters.azimuth_deg[{tid}]"] = e["azimuth_deg"]
        return paths.set_in(data, ("thrusters", "errors"), list(errors.values()))
    for leaf in d.leaves:
        nominal = paths.get_in(data, leaf.parts)
        x = draw(d.dist, nominal, rng)
        data = paths.set_in(data, leaf.parts, x)
        if d.kind == "firing":  # the valve opens later or earlier; the firing keeps its length
            end = leaf.parts[:-1] + ("end_s",)
            data = paths.set_in(data, end, paths.get_in(data, end) + (x - nominal))
        values[leaf.name] = x
    return data


def table_thrust(data: dict, tid: int) -> float:
    """Thruster `tid`'s thrust in the table of scenario data (before its magnitude error)."""
    th = data["thrusters"]
    if th.get("custom") is not None:
        return next(t["thrust_N"] for t in th["custom"] if t["id"] == tid)
    return th["thrust_N"]


# ---------------------------------------------------------------- building the plan


def build_plan(
    scenario: Scenario,
    dispersions: Dispersions,
    *,
    samples: int | None = None,
    seed: int | None = None,
) -> Plan:
    """The campaign's plan; `samples` and `seed` (the command line's) override the file's."""
    d = dispersions
    if not d.vary and not d.grid:
        raise DispersionError(
            "vary",
            "nothing to vary: give vary: (distributions) or grid: (a sweep)",
            "nothing_to_vary",
        )
    sweeps = [_sweep(scenario, key, values) for key, values in d.grid.items()]
    draws = [_draw(scenario, key, dist) for key, dist in d.vary.items()]
    per_point = samples if samples is not None else d.samples
    if per_point is None:
        if d.vary:
            raise DispersionError(
                "samples",
                "how many samples? give --samples or samples: in the dispersions file",
                "samples_missing",
            )
        per_point = 1
    root = (
        seed if seed is not None else d.seed if d.seed is not None else 0
    )  # never the OS's entropy: reproducible
    plan = Plan(scenario, sweeps, draws, per_point, root, d.collect, d.target, d)
    if plan.samples > 10_000_000:
        raise DispersionError(
            "samples",
            f"gives {plan.samples:,} samples (grid points × samples); at most 10,000,000",
            "too_many_samples",
            {"samples": plan.samples, "limit": 10_000_000},
        )
    if d.collect is not None:
        _check_collect(scenario, d.collect)
    return plan


def _sweep(scenario: Scenario, key: str, values: list[Any]) -> Sweep:
    where = f"grid.{key}"
    leaves = paths.resolve(scenario, paths.parse(key, where), where, numbers=False)
    numeric = all(
        isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in values
    )
    return Sweep(where, tuple(leaves), tuple(float(v) if numeric else v for v in values), numeric)


def _draw(scenario: Scenario, key: str, dist: Distribution) -> Draw:
    where = f"vary.{key}"
    parts = paths.parse(key, where)
    if parts[:2] in (THRUST, TILT):
        return _thruster_draw(scenario, parts, dist, where)
    if dist.cone is not None:
        raise DispersionError(
            f"{where}.cone",
            "a cone draws a thruster's direction: use it on thrusters.misalignment_deg",
            "cone_not_direction",
        )
    leaves = paths.resolve(scenario, parts, where, numbers=True)
    if dist.jitter is not None:
        for leaf in leaves:
            if leaf.parts[-1] not in TIME_FIELDS:
                raise DispersionError(
                    f"{where}.jitter",
                    f"jitter shifts a time ({', '.join(TIME_FIELDS)}); {leaf.name} is not one",
                    "jitter_not_time",
                    {"path": leaf.name},
                )
    if dist.normal is not None:
        for leaf in leaves:
            _check_normal(dist, leaf, where)
    firing = dist.jitter is not None and all(
        leaf.parts[0] == "firings" and leaf.parts[-1] == "start_s" for leaf in leaves
    )
    return Draw(where, "firing" if firing else "field", dist, leaves=tuple(leaves))


def _check_normal(dist: Distribution, leaf: paths.Leaf, where: str) -> None:
    try:
        mean, sigma = dist.normal.resolve(leaf.value)
    except Rule as e:
        raise DispersionError(
            f"{where}.normal.{e.path[0]}",
            f"{e.reason} ({leaf.name} is 0)",
            "percent_of_zero",
            {"path": leaf.name},
        ) from None
    if dist.normal.truncate is not None:
        low, high = dist.normal.truncate
        mass = truncated_mass(mean, sigma, low, high)
        if mass < MIN_TRUNCATED_MASS:
            raise DispersionError(
                f"{where}.normal.truncate",
                f"[{low:g}, {high:g}] holds {mass:.2g} of the normal({mean:g}, {sigma:g}) of {leaf.name}, less than "
                f"{MIN_TRUNCATED_MASS:g}: move the window over the mean or use uniform",
                "truncate_window",
                {"low": low, "high": high, "mass": mass, "path": leaf.name},
            )


def _thruster_draw(scenario: Scenario, parts: tuple, dist: Distribution, where: str) -> Draw:
    name = paths.render(parts[:2])
    th = scenario.thrusters
    ids = th.ids()
    rest = parts[2:]
    if not rest or rest == ("*",):
        chosen = tuple(ids)
    elif len(rest) == 1 and isinstance(rest[0], int):
        if rest[0] not in ids:
            raise DispersionError(
                where,
                f"{name}[k] takes a thruster number: thruster {rest[0]} does not exist ({th.describe_ids()})",
                "no_such_thruster",
                {"thruster": rest[0]},
            )
        chosen = (rest[0],)
    else:
        raise DispersionError(
            where,
            f"{name} takes at most one index, a thruster number or [*] ({name}[3])",
            "thruster_index",
            {"path": name},
        )
    if not chosen:
        raise DispersionError(where, "there are no thrusters", "no_thrusters")
    if parts[:2] == THRUST:
        if dist.cone is not None or dist.jitter is not None:
            raise DispersionError(
                where, f"{name} draws a thrust, N: use normal or uniform", "thrust_distribution"
            )
        if dist.normal is not None:
            for tid in chosen:
                _check_normal(dist, paths.Leaf(parts[:2] + (tid,), th.thrust_of(tid)), where)
        return Draw(where, "thrust", dist, thrusters=chosen)
    if dist.jitter is not None:
        raise DispersionError(
            where,
            f"{name} draws a direction: use cone, normal (sigma, deg, per tilt axis) or uniform",
            "tilt_distribution",
        )
    if dist.normal is not None:
        n = dist.normal
        if n.sigma is None or n.mean is not None or n.truncate is not None:
            raise DispersionError(
                f"{where}.normal",
                "a thruster's tilt takes sigma only (deg, each of the two tilt components normal about the table's direction)",
                "tilt_sigma_only",
            )
    if dist.uniform is not None and not 0.0 <= dist.uniform.low < dist.uniform.high <= 90.0:
        raise DispersionError(
            f"{where}.uniform", "the tilt angle's bounds must be within 0..90 deg", "tilt_bounds"
        )
    return Draw(where, "tilt", dist, thrusters=chosen)


def _check_collect(scenario: Scenario, collect: Collect) -> None:
    known = [c for c in COLUMNS if c != "t_s"] + (
        list(CONTROL_COLUMNS) if scenario.control is not None else []
    )
    for k, c in enumerate(collect.columns):
        if c not in known:
            extra = (
                ""
                if scenario.control is not None or c not in CONTROL_COLUMNS
                else " (a control column: the scenario has no control:)"
            )
            raise DispersionError(
                f"collect.columns[{k}]",
                f"{c!r} is not a time-series column{extra}; one of {', '.join(known)}",
                "not_a_column",
                {"column": c},
            )
    for k, t in enumerate(collect.times_s):
        if t > scenario.duration_s:
            raise DispersionError(
                f"collect.times_s[{k}]",
                f"{t:g} s is after the end of the run (duration_s = {scenario.duration_s:g})",
                "after_the_end",
                {"t_s": t, "duration_s": scenario.duration_s},
            )

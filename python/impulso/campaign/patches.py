"""A campaign's samples as patches of its base scenario's compiled problem (docs/campaigns.md,
"Performance").

Validating and compiling a whole scenario per sample costs ten times what the core takes to run
it. Most campaigns draw numbers whose place in the core's problem is known: each thruster's
thrust and tilt, the firings' times, the initial rates. For such a plan `Patches.of(plan)`
compiles the base once; `realise(ks)` draws samples ks exactly as `Plan.realise` does (the same
generator per sample, the same draws in the same order), checks them, and gives each sample it
accepts its row of numbers for the core (`_core.propagate_patched`: the base problem with the
row written at `pointers`).

It accepts a sample only when the full validation surely would: the drawn fields within their
bounds, the firings in the base's order, and upper bounds on the thrust acceleration, Δv,
propellant and step estimate (engine/cost.py) within half their limits. Any other sample takes
the full path (`Plan.scenario_of` and compile), which accepts or refuses it with the rule's own
message; so the accept/refuse of a campaign is the full validation's, sample by sample.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from impulso.campaign.distributions import draw, draw_tilt
from impulso.campaign.sampling import Plan, table_thrust
from impulso.constants import G0, R_EARTH
from impulso.engine import cost
from impulso.engine.compile import (
    direction_pointers,
    firing_order,
    firing_pointers,
    rate_pointer,
    real_thrusters_b,
    thrust_pointer,
    thrusters_b,
)
from impulso.scenario.limits import (
    CORE_MAX_STEPS,
    MAX_DELTA_V_M_S,
    MAX_RATE_RAD_S,
    MAX_THRUST_ACCEL_M_S2,
    MIN_FIRING_S,
    MIN_MASS_KG,
)
from impulso.scenario.models import Firing
from impulso.scenario.thruster_faults import ThrusterError, tilt

# The bounds are taken at this fraction of their limits: the float rounding of a bound is far
# inside it, and a sample that near a limit is rare enough to take the full path.
MARGIN = 0.5


@dataclass(frozen=True)
class _Op:
    """One number drawn: its column, what it sets and the draw's parameters."""

    kind: str  # "thrust", "azimuth" (with "tilt" the column before), "tilt", "firing", "rate"
    column: int
    index: int  # thruster id, firing index or rate axis
    dist: object
    nominal: float
    mean: float = math.nan
    sigma: float = math.nan  # normal and jitter: x = mean + sigma z, z standard normal
    simple: bool = False


def _bounds(model, name: str) -> tuple[float, float]:
    """[ge, le] of a float field of a scenario model, from its own metadata."""
    meta = model.model_fields[name].metadata
    lo = next(m.ge for m in meta if hasattr(m, "ge"))
    hi = next(m.le for m in meta if hasattr(m, "le"))
    return lo, hi


class Patches:
    def __init__(self, plan: Plan, ops: list[_Op]):
        s = plan.scenario
        self.plan, self.ops = plan, ops
        self.problem = s.compile()
        table = thrusters_b(s)
        self.table = table
        real = real_thrusters_b(s)
        self.duration = s.duration_s
        # The firings in the compiled order (by start, then thruster), as positions of the list.
        self.order = firing_order(s)
        self.position = {k: p for p, k in enumerate(self.order)}
        self.fired = sorted({f.thruster for f in s.firings})
        self.thrust0 = {tid: real[tid - 1]["thrust"] for tid in s.thrusters.ids()}
        self.lever = {
            tid: math.sqrt(sum(x * x for x in table[tid - 1]["position_b"]))
            for tid in s.thrusters.ids()
        }
        self.isp = {tid: s.thrusters.by_id(tid)[1] for tid in s.thrusters.ids()}
        self.inertia_min = float(np.linalg.eigvalsh(s.spacecraft.inertia_b())[0])
        self.n0 = 2 * math.pi / s.orbit.local_period()
        self.pointers: list[str] = []
        for op in ops:
            if op.kind == "thrust":
                self.pointers.append(thrust_pointer(op.index))
            elif op.kind == "azimuth":
                self.pointers += direction_pointers(op.index)
            elif op.kind == "firing":
                self.pointers += firing_pointers(self.position[op.index])
            elif op.kind == "rate":
                self.pointers.append(rate_pointer(op.index))

    @classmethod
    def of(cls, plan: Plan) -> Patches | None:
        """The plan's patches, or None when some draw has no known place in the problem (a grid,
        control, failures, a field other than the initial rates or a firing's start)."""
        s = plan.scenario
        if plan.sweeps or not plan.draws or s.control is not None or s.thrusters.failures:
            return None
        base = plan.base
        errors = {e.thruster: e for e in s.thrusters.errors}
        ops: list[_Op] = []
        seen: set[tuple] = set()
        for d in plan.draws:
            if d.kind in ("thrust", "tilt"):
                for tid in d.thrusters:
                    if (d.kind, tid) in seen:
                        return None
                    seen.add((d.kind, tid))
                    if d.kind == "tilt":
                        ops.append(_Op("tilt", len(ops), tid, d.dist, math.nan))
                        ops.append(_Op("azimuth", len(ops), tid, d.dist, math.nan))
                        continue
                    table = table_thrust(base, tid)
                    e = errors.get(tid)
                    ops.append(
                        _op(
                            "thrust",
                            len(ops),
                            tid,
                            d.dist,
                            table * (1.0 + (e.thrust_pct if e else 0.0) / 100.0),
                        )
                    )
                continue
            for leaf in d.leaves:
                p = leaf.parts
                if d.kind == "firing" and len(p) == 3 and p[0] == "firings" and p[2] == "start_s":
                    kind, index = "firing", p[1]
                elif d.kind == "field" and len(p) == 3 and p[:2] == ("attitude", "rate_rad_s"):
                    kind, index = "rate", p[2]
                else:
                    return None
                if (kind, index) in seen:
                    return None
                seen.add((kind, index))
                ops.append(_op(kind, len(ops), index, d.dist, float(leaf.value)))
        return cls(plan, ops)

    @property
    def simple(self) -> bool:
        """Every draw a plain normal (or jitter): a sample's numbers are one call of its generator."""
        return all(op.simple for op in self.ops)

    def draws(self, ks: np.ndarray) -> np.ndarray:
        """The drawn numbers of samples ks (a row each, in the plan's column order), the numbers
        `Plan.realise` draws."""
        plan, ops = self.plan, self.ops
        out = np.empty((len(ks), len(ops)))
        within = [int(k) % plan.per_point for k in ks]
        if self.simple:
            for row, w in enumerate(within):
                out[row] = _rng(plan.seed, w).standard_normal(len(ops))
            mean = np.array([op.mean for op in ops])
            sigma = np.array([op.sigma for op in ops])
            # rng.normal(mean, sigma) is mean + sigma z; jitter is nominal + normal(0, sigma).
            jitter = np.array([op.dist.jitter is not None for op in ops])
            return np.where(jitter, mean + (0.0 + sigma * out), mean + sigma * out)
        for row, w in enumerate(within):
            rng = _rng(plan.seed, w)
            for op in ops:
                if op.kind == "tilt":
                    out[row, op.column : op.column + 2] = draw_tilt(op.dist, rng)
                elif op.kind != "azimuth":
                    out[row, op.column] = draw(op.dist, op.nominal, rng)
        return out

    def realise(self, ks: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(drawn numbers of every sample, which samples are accepted, the accepted samples' rows
        of numbers at `pointers`)."""
        x = self.draws(ks)
        ok = np.ones(len(ks), bool)
        cols: list[np.ndarray] = []
        thrust = dict(self.thrust0)
        lengths = {
            k: min(f.end_s, self.duration) - f.start_s
            for k, f in enumerate(self.plan.scenario.firings)
        }
        starts = {k: np.full(len(ks), f.start_s) for k, f in enumerate(self.plan.scenario.firings)}
        rates = list(self.plan.scenario.attitude.rate_rad_s)
        firings = self.plan.scenario.firings
        for op in self.ops:
            v = x[:, op.column]
            if op.kind == "thrust":
                table = table_thrust(self.plan.base, op.index)
                pct = (v / table - 1.0) * 100.0
                ok &= _within(pct, ThrusterError, "thrust_pct")
                thrust[op.index] = self.table[op.index - 1]["thrust"] * (1.0 + pct / 100.0)
                cols.append(thrust[op.index])
            elif op.kind == "tilt":
                ok &= _within(v, ThrusterError, "misalignment_deg") & _within(
                    x[:, op.column + 1], ThrusterError, "azimuth_deg"
                )
            elif op.kind == "azimuth":
                d0 = self.table[op.index - 1]["direction_b"]
                mis = x[:, op.column - 1]
                dirs = np.array(
                    [tilt(d0, m, a) if m != 0.0 else d0 for m, a in zip(mis.tolist(), v.tolist())]
                )
                cols += [dirs[:, 0], dirs[:, 1], dirs[:, 2]]
            elif op.kind == "firing":
                f = firings[op.index]
                end = f.end_s + (v - op.nominal)
                ok &= _within(v, Firing, "start_s") & _within(end, Firing, "end_s")
                ok &= (end > v) & (end - v >= MIN_FIRING_S) & ~(v > self.duration - MIN_FIRING_S)
                starts[op.index] = v
                lengths[op.index] = np.minimum(end, self.duration) - v
                cols += [
                    np.array([round(t, 9) for t in v.tolist()]),
                    np.minimum(np.array([round(t, 9) for t in end.tolist()]), self.duration),
                ]
            else:  # a rate
                ok &= np.isfinite(v) & ~(np.abs(v) > MAX_RATE_RAD_S)
                rates[op.index] = v
                cols.append(v)
        ok &= self._in_order(starts, len(ks))
        ok &= self._within_cost(thrust, lengths, rates, len(ks))
        rows = np.column_stack(cols)[ok] if cols else np.empty((int(ok.sum()), 0))
        return x, ok, rows

    def _in_order(self, starts: dict[int, np.ndarray], n: int) -> np.ndarray:
        """The firings sort as the base's do (by start, then thruster): the rows' places hold."""
        ok = np.ones(n, bool)
        firings = self.plan.scenario.firings
        for a, b in zip(self.order[:-1], self.order[1:]):
            ta, tb = firings[a].thruster, firings[b].thruster
            ok &= (starts[a] < starts[b]) | ((starts[a] == starts[b]) & (ta < tb))
        return ok

    def _within_cost(self, thrust: dict, lengths: dict, rates: list, n: int) -> np.ndarray:
        """Upper bounds on what cost.motion estimates, within MARGIN of each limit: every thruster
        that fires at once (|Σ f| ≤ Σ |f|, |p × f| ≤ |p| |f|, |I⁻¹ τ| ≤ |τ| / λmin), for the sum
        of the firings' lengths, at the lowest mass they can leave."""
        s = self.plan.scenario
        if not self.fired:
            return np.ones(n, bool)
        zero = np.zeros(n)
        force = sum((zero + thrust[t] for t in self.fired), zero)
        torque = sum((zero + thrust[t] * self.lever[t] for t in self.fired), zero)
        on = sum((zero + np.maximum(lengths[k], 0.0) for k in lengths), zero)
        burnt = zero.copy()
        for k, f in enumerate(s.firings):
            isp = self.isp[f.thruster]
            if isp is not None:
                burnt = burnt + thrust[f.thruster] / (isp * G0) * np.maximum(lengths[k], 0.0)
        m0 = s.spacecraft.mass_kg
        low = m0 - burnt
        ok = low >= MIN_MASS_KG / MARGIN
        low = np.where(ok, low, 1.0)
        spin0 = np.sqrt(sum((zero + r) ** 2 for r in rates))
        spin = spin0 + torque / self.inertia_min * (m0 / low) * on
        dv = force * on / low
        ok &= force / low <= MARGIN * MAX_THRUST_ACCEL_M_S2
        ok &= dv <= MARGIN * MAX_DELTA_V_M_S
        it = s.integrator
        # cost.check refuses rk4 only past its stability on the known spin, and a known adaptive
        # motion only beyond twice the core's step limit: the bound within MARGIN of each.
        if it.method == "rk4":
            return ok & (spin * it.step_s <= MARGIN * cost.RK4_MAX_TURN_PER_STEP_RAD)
        c, order = cost.STEPS_PER_RAD[it.method]
        radians = spin * s.duration_s + (self.n0 + dv / R_EARTH) * s.duration_s + math.pi
        return ok & (c * it.rtol ** (-1.0 / order) * radians <= MARGIN * 2 * CORE_MAX_STEPS)

    def problem_of(self, row: np.ndarray) -> dict:
        """The compiled problem of one accepted row (what the core builds from the patch)."""
        import copy

        p = copy.deepcopy(self.problem)
        for pointer, value in zip(self.pointers, row.tolist()):
            *path, last = [int(x) if x.isdigit() else x for x in pointer.split("/")[1:]]
            target = p
            for part in path:
                target = target[part]
            target[last] = value
        return p


def _op(kind: str, column: int, index: int, dist, nominal: float) -> _Op:
    if dist.normal is not None and dist.normal.truncate is None:
        mean, sigma = dist.normal.resolve(nominal)
        return _Op(kind, column, index, dist, nominal, mean, sigma, True)
    if dist.jitter is not None:
        return _Op(kind, column, index, dist, nominal, nominal, dist.jitter.sigma_s, True)
    return _Op(kind, column, index, dist, nominal)


def _rng(seed: int, within: int) -> np.random.Generator:
    # Plan.realise's generator: default_rng(SeedSequence(...)) is a PCG64 Generator.
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(within,))))


def _within(v: np.ndarray, model, name: str) -> np.ndarray:
    lo, hi = _bounds(model, name)
    return np.isfinite(v) & (v >= lo) & (v <= hi)

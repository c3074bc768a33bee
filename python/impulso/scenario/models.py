"""The scenario: what a user writes (docs/scenario.md), validated.

This module is the one source of truth for the scenario's fields, defaults (the thesis app's,
chapter 5 of the thesis), units and rules; the JSON Schema in `schema/scenario.schema.json` is
generated from it. Every model forbids unknown keys, every number must be finite and within a
physical bound (`limits.py`, each with its reason), and every rule that fails names the field it
concerns. A scenario that validates compiles; what it costs is judged by `engine/cost.py` (certain excess
refused, bounds warned) and, during the run, by the core's checks and step limit.

Decisions worth knowing:
- A firing that starts at or after `duration_s` (less 1 µs) is rejected (it would never happen: almost
  surely a typo); one that ends after `duration_s` is clipped at compile time (the run ends
  mid-burn). Firings may overlap, also two of the same thruster: the thruster is then on over
  their union (its force is not doubled).
- Firing times are rounded to the nanosecond when compiled (a firing lasts at least 1 µs).
- A custom thruster's `direction` may have any non-zero length; it is normalised when compiled.
- With an `isp_s`, the scheduled propellant must leave at least 1 g (MIN_MASS_KG) of vehicle.
- The inertia tensor, given or the box's, must be invertible in double precision: principal
  moments within 1e-10..1e9 kg·m² and a condition number (largest / smallest) of at most 1e12.
"""

from __future__ import annotations

import math
from datetime import datetime, timezone
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import Field, PrivateAttr, ValidationInfo, field_validator, model_validator

from impulso.constants import G0, MU_EARTH, R_EARTH
from impulso.environment.eop import EopError, read_eop
from impulso.environment.space_weather import SpaceWeatherError, run_span_mjd
from impulso.environment.time_scales import decimal_year
from impulso.scenario import checks
from impulso.scenario.control import Control
from impulso.scenario.environment import (
    IGRF_YEARS,
    MAX_FACETS,
    Drag,
    Facet,
    GravityField,
    Magnetic,
    Output,
    SpaceWeatherFile,
    Srp,
    Surface,
)
from impulso.scenario.issues import Rule
from impulso.scenario.limits import (
    CORE_MAX_STEPS,
    MAX_ALTITUDE_KM,
    MAX_DURATION_S,
    MAX_EPOCH,
    MAX_FIRINGS,
    MAX_INERTIA_CONDITION,
    MAX_ISP_S,
    MAX_MASS_KG,
    MAX_MOMENT_KGM2,
    MAX_POSITION_M,
    MAX_RADIUS_KM,
    MAX_RADIUS_M,
    MAX_RATE_RAD_S,
    MAX_SIZE_M,
    MAX_SPEED_PER_ESCAPE,
    MAX_THRUST_N,
    MAX_THRUSTERS,
    MIN_DURATION_S,
    MIN_EPOCH,
    MIN_FIRING_S,
    MIN_ISP_S,
    MIN_MASS_KG,
    MIN_MOMENT_KGM2,
    MIN_SIZE_M,
    MIN_THRUST_N,
    MIN_TIME_STEP_S,
    shortest_ramp_s,
)
from impulso.scenario.output_rows import too_many_rows
from impulso.scenario.strict import Strict, validate_branch
from impulso.scenario.thruster_faults import Failure, ThrusterError
from impulso.scenario.tle import check_lines, epoch_of, teme_at


def _bounded(lo: float | None, hi: float | None, *, gt: bool = False) -> Any:
    kw: dict[str, Any] = {"allow_inf_nan": False}
    if lo is not None:
        kw["gt" if gt else "ge"] = lo
    if hi is not None:
        kw["le"] = hi
    return Annotated[float, Field(**kw)]


Finite = Annotated[float, Field(allow_inf_nan=False)]
Vec3 = Annotated[list[Finite], Field(min_length=3, max_length=3)]
Angle = _bounded(-360.0, 360.0)
Inclination = _bounded(0.0, 180.0)
Mass = _bounded(MIN_MASS_KG, MAX_MASS_KG)
Size = _bounded(MIN_SIZE_M, MAX_SIZE_M)
Thrust = _bounded(MIN_THRUST_N, MAX_THRUST_N)
Isp = _bounded(MIN_ISP_S, MAX_ISP_S)
Time = _bounded(0.0, MAX_DURATION_S)
Step = _bounded(MIN_TIME_STEP_S, MAX_DURATION_S)
Position = _bounded(-MAX_POSITION_M, MAX_POSITION_M)
Radius = _bounded(-MAX_RADIUS_M, MAX_RADIUS_M)

DEFAULT_EPOCH = datetime(2026, 1, 1, tzinfo=timezone.utc)


# ---------------------------------------------------------------- spacecraft


class Spacecraft(Strict):
    """The rigid vehicle: a uniform box unless `inertia_kgm2` is given."""

    mass_kg: Mass = Field(
        5.0,
        description=f"Initial (wet) mass, kg, from {MIN_MASS_KG:g} (a chip-sat) to {MAX_MASS_KG:g}.",
    )
    size_m: Annotated[list[Size], Field(min_length=3, max_length=3)] = Field(
        default_factory=lambda: [0.1, 0.1, 0.1],
        description="Box edges along body x, y, z, m, each from 0.001 to 100. Places the cube8 thrusters "
        "and gives the box inertia.",
    )
    inertia_kgm2: list[Finite] | list[Vec3] | None = Field(
        None,
        description="Principal moments [Ixx, Iyy, Izz] or a symmetric 3x3 tensor about the centre of mass, "
        "body axes, kg·m²; overrides the uniform box. Scales with the mass as propellant is used. "
        f"Principal moments from {MIN_MOMENT_KGM2:g} to {MAX_MOMENT_KGM2:g} kg·m², largest/smallest at most "
        f"{MAX_INERTIA_CONDITION:g} (the core inverts it).",
    )
    surface: Surface = Field(
        default_factory=Surface, description="The box's faces' drag and reflection coefficients."
    )
    facets: Annotated[list[Facet], Field(max_length=MAX_FACETS)] = Field(
        default_factory=list,
        description="Flat plates besides the box's six faces (deployed panels), for drag and SRP.",
    )

    @field_validator("inertia_kgm2", mode="before")
    @classmethod
    def _inertia_shape(cls, v: Any) -> Any:
        if v is None:
            return v
        shape_msg = "must be 3 principal moments [Ixx, Iyy, Izz] or a 3x3 tensor"
        if not isinstance(v, (list, tuple)) or len(v) != 3:
            raise Rule(shape_msg, code="inertia_shape")
        rows = v if all(isinstance(x, (list, tuple)) for x in v) else None
        flat = [x for row in rows for x in row] if rows else list(v)
        if rows and any(len(r) != 3 for r in rows):
            raise Rule(shape_msg, code="inertia_shape")
        for x in flat:
            if isinstance(x, bool) or not isinstance(x, (int, float)):
                raise Rule(shape_msg, code="inertia_shape")
            if not math.isfinite(x):
                raise Rule("must contain finite numbers only", code="not_finite")
        return [list(map(float, r)) for r in rows] if rows else [float(x) for x in v]

    @field_validator("inertia_kgm2")
    @classmethod
    def _inertia_physical(cls, v: Any) -> Any:
        if v is None:
            return v
        m = np.diag(v) if not isinstance(v[0], list) else np.array(v, dtype=float)
        scale = float(np.max(np.abs(m)))
        if scale > MAX_MOMENT_KGM2:
            raise Rule(
                f"components must be at most {MAX_MOMENT_KGM2:g} kg·m² in magnitude (got {scale:.4g})",
                code="inertia_too_large",
                params={"limit": MAX_MOMENT_KGM2},
            )
        if scale == 0 or not np.allclose(m, m.T, rtol=0, atol=1e-9 * scale):
            raise Rule(
                "must be symmetric with non-zero moments" if scale else "must not be zero",
                code="inertia_not_symmetric",
            )
        eig = np.linalg.eigvalsh(m)
        if eig[0] <= 0:
            raise Rule(
                "must be positive definite (all principal moments greater than 0)",
                code="inertia_not_positive",
            )
        l1, l2, l3 = eig
        if l1 + l2 < l3 * (1 - 1e-9):
            raise Rule(
                "principal moments must satisfy the triangle inequality "
                f"(I1 + I2 >= I3; got {l1:.6g} + {l2:.6g} < {l3:.6g}): no rigid body has them",
                code="inertia_triangle",
            )
        check_invertible(eig)
        return v

    @model_validator(mode="after")
    def _box_invertible(self) -> Spacecraft:
        # The bounds on mass and size keep the box within these limits; checked all the same,
        # since the core inverts whatever it is given.
        if self.inertia_kgm2 is None:
            try:
                check_invertible(sorted(self.box_moments()))
            except Rule as e:
                raise Rule(
                    f"the box inertia of size_m and mass_kg: {e.reason}",
                    "size_m",
                    code="box_inertia",
                ) from None
        return self

    def box_moments(self) -> list[float]:
        """Principal moments of the uniform box of `size_m` and `mass_kg`, kg·m²."""
        x, y, z = self.size_m
        return [self.mass_kg / 12.0 * q for q in (y * y + z * z, x * x + z * z, x * x + y * y)]

    def diagonal_inertia(self) -> list[float] | None:
        """[Ixx, Iyy, Izz] when the inertia is diagonal in body axes (the box, or moments given)."""
        v = self.inertia_kgm2
        if v is None:
            return self.box_moments()
        return None if isinstance(v[0], list) else list(v)

    def inertia_b(self) -> np.ndarray:
        """Inertia tensor, kg·m², body axes, at `mass_kg`."""
        if self.inertia_kgm2 is None:
            return np.diag(self.box_moments())
        v = self.inertia_kgm2
        return (
            np.array(v, dtype=float)
            if isinstance(v[0], list)
            else np.diag(np.array(v, dtype=float))
        )


def check_invertible(eig: np.ndarray) -> None:
    """Principal moments (ascending) the core can invert, with physical magnitudes."""
    lo, hi = float(eig[0]), float(eig[-1])  # ascending
    if lo < MIN_MOMENT_KGM2:
        raise Rule(
            f"smallest principal moment {lo:.4g} kg·m² is below {MIN_MOMENT_KGM2:g} kg·m² "
            "(a 1 g, 1 mm body has 1.7e-10): check the units",
            code="inertia_too_small",
            params={"limit": MIN_MOMENT_KGM2},
        )
    if hi > MAX_MOMENT_KGM2:
        raise Rule(
            f"largest principal moment {hi:.4g} kg·m² is above {MAX_MOMENT_KGM2:g} kg·m²: check the units",
            code="inertia_too_large",
            params={"limit": MAX_MOMENT_KGM2},
        )
    if hi / lo > MAX_INERTIA_CONDITION:
        raise Rule(
            f"inertia is ill-conditioned (condition number {hi / lo:.3g}, at most {MAX_INERTIA_CONDITION:g}): "
            "its inverse would lose every significant digit; no rigid body is that thin",
            code="inertia_ill_conditioned",
        )


# ---------------------------------------------------------------- thrusters


class CustomThruster(Strict):
    id: int = Field(
        ge=1, le=MAX_THRUSTERS, description="Thruster number used by `firings` (1..64)."
    )
    position_m: Annotated[list[Position], Field(min_length=3, max_length=3)] = Field(
        description="Nozzle position from the centre of mass, body axes, m (each within ±100)."
    )
    direction: Vec3 = Field(
        description="Direction of the force on the vehicle, body axes (Basilisk's thrDir_B); normalised."
    )
    thrust_N: Thrust = Field(description="Thrust while firing, N, from 1e-9 to 1e6.")
    isp_s: Isp | None = Field(
        None, description="Specific impulse, s, from 1 to 1e5; null: no propellant use."
    )

    @field_validator("direction")
    @classmethod
    def _nonzero(cls, v: list[float]) -> list[float]:
        if math.hypot(*v) < 1e-9:
            raise Rule("must be a non-zero vector", code="zero_vector")
        return v

    def unit_direction(self) -> list[float]:
        n = math.hypot(*self.direction)  # hypot: no overflow for components near 1e308
        return [x / n for x in self.direction]


class Thrusters(Strict):
    """Either the thesis's eight corner thrusters (`layout: cube8`) or a `custom` list."""

    layout: Literal["cube8"] | None = Field(
        None,
        description="cube8: the thesis's eight corner thrusters (docs/conventions.md), scaled to "
        "spacecraft.size_m (the default).",
    )
    thrust_N: Thrust | None = Field(
        None, description="cube8: every thruster's thrust, N, from 1e-9 to 1e6 (default 1)."
    )
    isp_s: Isp | None = Field(
        None, description="cube8: specific impulse, s, from 1 to 1e5; null: no propellant use."
    )
    custom: list[CustomThruster] | None = Field(None, description="Thrusters in any layout.")
    min_on_time_s: Annotated[float, Field(ge=0.0, le=1.0, allow_inf_nan=False)] = Field(
        0.0,
        description="Shortest valve opening the controller commands, s (the minimum impulse bit; 0: ideal "
        "valves). Used by `control`; hand-written firings are taken as written.",
    )
    ramp_up_s: Annotated[float, Field(ge=0.0, le=10.0, allow_inf_nan=False)] = Field(
        0.0,
        description="A valve's thrust rises from 0 to full over this time after it opens, s (0: at once).",
    )
    ramp_down_s: Annotated[float, Field(ge=0.0, le=10.0, allow_inf_nan=False)] = Field(
        0.0,
        description="And falls from full to 0 over this time after it closes, s (from wherever it got to).",
    )
    errors: Annotated[list[ThrusterError], Field(max_length=MAX_THRUSTERS)] = Field(
        default_factory=list,
        description="How the real thrusters differ from the table (thrust_pct, misalignment_deg, azimuth_deg): "
        "the propagation flies them, a controller allocates with the table.",
    )
    failures: Annotated[list[Failure], Field(max_length=MAX_THRUSTERS)] = Field(
        default_factory=list,
        description="Valves stuck off or on from at_s, on hand-written firings and control pulses alike.",
    )

    @model_validator(mode="after")
    def _one_layout(self) -> Thrusters:
        if self.custom is not None:
            for name in ("layout", "thrust_N", "isp_s"):
                if getattr(self, name) is not None:
                    raise Rule(
                        "give either layout (with thrust_N and isp_s) or custom, not both",
                        name,
                        code="layout_or_custom",
                    )
            seen: dict[int, int] = {}
            for k, t in enumerate(self.custom):
                if t.id in seen:
                    raise Rule(
                        f"duplicate id {t.id} (also custom[{seen[t.id]}])",
                        "custom",
                        k,
                        "id",
                        code="duplicate_id",
                        params={"id": t.id},
                    )
                seen[t.id] = k
        else:
            if self.layout is None:
                self.layout = "cube8"
            if self.thrust_N is None:
                self.thrust_N = 1.0
        ids = set(self.ids())
        for name in ("errors", "failures"):
            seen: dict[int, int] = {}
            for k, item in enumerate(getattr(self, name)):
                if item.thruster not in ids:
                    raise Rule(
                        f"thruster {item.thruster} does not exist ({self.describe_ids()})",
                        name,
                        k,
                        "thruster",
                        code="no_such_thruster",
                        params={"thruster": item.thruster},
                    )
                if item.thruster in seen:
                    raise Rule(
                        f"thruster {item.thruster} is listed twice (also {name}[{seen[item.thruster]}])",
                        name,
                        k,
                        "thruster",
                        code="thruster_twice",
                        params={"thruster": item.thruster},
                    )
                seen[item.thruster] = k
        return self

    def thrust_of(self, tid: int) -> float:
        """The real thrust of thruster `tid`, N (its table value with its magnitude error)."""
        pct = next((e.thrust_pct for e in self.errors if e.thruster == tid), 0.0)
        return self.by_id(tid)[0] * (1.0 + pct / 100.0)

    def ids(self) -> list[int]:
        return [t.id for t in self.custom] if self.custom is not None else list(range(1, 9))

    def describe_ids(self) -> str:
        if self.custom is None:
            return "cube8 has thrusters 1..8"
        ids = self.ids()
        return (
            f"custom thrusters are {', '.join(map(str, ids))}" if ids else "there are no thrusters"
        )

    def by_id(self, tid: int) -> tuple[float, float | None]:
        """(thrust_N, isp_s) of thruster `tid`."""
        if self.custom is None:
            return float(self.thrust_N), self.isp_s
        t = next(t for t in self.custom if t.id == tid)
        return t.thrust_N, t.isp_s


class Firing(Strict):
    thruster: int = Field(ge=1, le=MAX_THRUSTERS, description="Thruster number (1..8 for cube8).")
    start_s: Time = Field(description="Valve opens, s.")
    end_s: Time = Field(description="Valve closes, s (clipped to duration_s; at most 30 days).")

    @model_validator(mode="after")
    def _ordered(self) -> Firing:
        if not self.end_s > self.start_s:
            raise Rule(
                "must be greater than start_s", "end_s", code="after", params={"other": "start_s"}
            )
        if self.end_s - self.start_s < MIN_FIRING_S:
            raise Rule(
                f"must be at least {MIN_FIRING_S:g} s after start_s",
                "end_s",
                code="after",
                params={"other": "start_s", "min_s": MIN_FIRING_S},
            )
        return self


# ---------------------------------------------------------------- orbit


class Circular(Strict):
    altitude_km: _bounded(0.0, MAX_ALTITUDE_KM, gt=True) = Field(
        1000.0,
        description="Height above the equatorial radius, km, at most 1.49 million km (the radius stays "
        "inside the Earth's Hill sphere, 1.5 million km).",
    )
    inclination_deg: Inclination = 0.0
    raan_deg: Angle = 0.0
    arg_latitude_deg: Angle = Field(
        0.0,
        description="Position on the circle from the ascending node (from +X if equatorial), "
        "in the direction of motion, deg: the thesis app's 'initial trajectory'.",
    )


class Keplerian(Strict):
    a_km: _bounded(0.0, MAX_RADIUS_KM, gt=True) = Field(
        description="Semi-major axis, km; the apoapsis a·(1 + e) at most 1.5 million km (the Earth's Hill sphere)."
    )
    e: Annotated[float, Field(ge=0.0, lt=1.0, allow_inf_nan=False)] = Field(
        0.0, description="Eccentricity, 0 <= e < 1 (use `state` for escape trajectories)."
    )
    i_deg: Inclination = 0.0
    raan_deg: Angle = 0.0
    argp_deg: Angle = 0.0
    nu_deg: Angle = 0.0


class StateVector(Strict):
    r_m: Annotated[list[Radius], Field(min_length=3, max_length=3)] = Field(
        description="Position, ECI, m: above the surface, |r| at most 1.5e9 (the Earth's Hill sphere)."
    )
    v_m_s: Vec3 = Field(
        description="Velocity, ECI, m/s: |v| at most 3 times the escape speed at |r|."
    )


ORBIT_FORMS = ("circular", "keplerian", "state", "tle")


class Orbit(Strict):
    """Exactly one of `circular`, `keplerian`, `state`, `tle`; plus the epoch."""

    circular: Circular | None = None
    keplerian: Keplerian | None = None
    state: StateVector | None = None
    tle: list[Annotated[str, Field(max_length=200)]] | None = Field(
        None,
        description="A two-line element set (its two lines, 69 characters each, checksums checked), propagated "
        "by SGP4 to `epoch` and turned from TEME into GCRF (docs/models.md). Without an `epoch`, the TLE's own.",
    )
    epoch: datetime = Field(
        DEFAULT_EPOCH,
        description="UTC epoch of t = 0 (ISO 8601; no offset means UTC), from 1900-01-01 to 2200-01-01 UTC.",
    )
    # SGP4's TEME state at the epoch (m, m/s), kept from validation for the compiler.
    _teme: tuple[list[float], list[float]] | None = PrivateAttr(None)

    @field_validator("tle")
    @classmethod
    def _tle_lines(cls, v: list[str] | None) -> list[str] | None:
        return None if v is None else list(check_lines(v))

    @field_validator("epoch")
    @classmethod
    def _utc(cls, v: datetime) -> datetime:
        # The year first: converting 0001-01-01T00:00+14:00 to UTC would overflow `datetime`.
        rule = f"must be from {MIN_EPOCH:%Y-%m-%d} to {MAX_EPOCH:%Y-%m-%d} UTC"
        if not MIN_EPOCH.year <= v.year <= MAX_EPOCH.year:
            raise Rule(f"{rule} (got year {v.year})", code="epoch_range")
        v = v.replace(tzinfo=timezone.utc) if v.tzinfo is None else v.astimezone(timezone.utc)
        if not MIN_EPOCH <= v <= MAX_EPOCH:
            raise Rule(f"{rule} (got {v.isoformat()})", code="epoch_range")
        return v

    @model_validator(mode="after")
    def _exactly_one(self) -> Orbit:
        given = [k for k in ORBIT_FORMS if getattr(self, k) is not None]
        if len(given) != 1:
            what = "none" if not given else " and ".join(given)
            raise Rule(
                f"give exactly one of {', '.join(ORBIT_FORMS)} (got {what})", code="one_orbit"
            )
        if self.tle is not None:
            if "epoch" not in self.model_fields_set:
                self.epoch = epoch_of(*self.tle)
                if not MIN_EPOCH <= self.epoch <= MAX_EPOCH:
                    raise Rule(
                        f"the TLE's epoch {self.epoch.isoformat()} is outside {MIN_EPOCH:%Y}..{MAX_EPOCH:%Y}",
                        "tle",
                        code="epoch_range",
                    )
            try:
                self._teme = teme_at(*self.tle, self.epoch)
            except Rule as e:
                raise Rule(e.reason, "tle", code="tle_invalid") from None
        if self.keplerian is not None:
            k = self.keplerian
            rp = k.a_km * 1e3 * (1 - k.e)
            if rp <= R_EARTH:
                raise Rule(
                    f"periapsis a_km·(1 − e) = {rp / 1e3:.3f} km is below the Earth's surface "
                    f"({R_EARTH / 1e3:.3f} km)",
                    "keplerian",
                    code="periapsis_below_surface",
                )
            ra = k.a_km * 1e3 * (1 + k.e)
            if ra > MAX_RADIUS_M:
                raise Rule(
                    f"apoapsis a_km·(1 + e) = {ra / 1e3:.6g} km is beyond the Earth's Hill sphere "
                    f"({MAX_RADIUS_KM:g} km), where the Sun, not the Earth, holds the vehicle",
                    "keplerian",
                    code="beyond_hill_sphere",
                )
        if self.state is not None:
            rn = math.hypot(*self.state.r_m)
            if rn <= R_EARTH:
                raise Rule(
                    f"|r_m| = {rn:.6g} m is below the Earth's surface ({R_EARTH:.0f} m)",
                    "state",
                    "r_m",
                    code="below_surface",
                )
            if rn > MAX_RADIUS_M:
                raise Rule(
                    f"|r_m| = {rn:.6g} m is beyond the Earth's Hill sphere ({MAX_RADIUS_M:g} m), "
                    "where the Sun, not the Earth, holds the vehicle",
                    "state",
                    "r_m",
                    code="beyond_hill_sphere",
                )
            vn = math.hypot(*self.state.v_m_s)
            v_max = MAX_SPEED_PER_ESCAPE * math.sqrt(2 * MU_EARTH / rn)
            if vn > v_max:
                raise Rule(
                    f"|v_m_s| = {vn:.6g} m/s is more than {MAX_SPEED_PER_ESCAPE:g} times the escape speed at |r_m| "
                    f"(at most {v_max:.6g} m/s): check the units (m/s)",
                    "state",
                    "v_m_s",
                    code="too_fast",
                )
            r = np.array(self.state.r_m)
            v = np.array(self.state.v_m_s)
            h = np.linalg.norm(np.cross(r, v))
            if h <= 1e-9 * rn * max(vn, 1e-300):
                raise Rule(
                    "must not be zero or parallel to r_m (no orbit plane, LVLH undefined)",
                    "state",
                    "v_m_s",
                    code="velocity_parallel",
                )
        return self

    def initial_radius(self) -> float:
        """|r| at t = 0, m."""
        if self.circular is not None:
            return R_EARTH + self.circular.altitude_km * 1e3
        if self.keplerian is not None:
            k = self.keplerian
            p = k.a_km * 1e3 * (1 - k.e * k.e)
            return p / (1 + k.e * math.cos(math.radians(k.nu_deg)))
        if self.tle is not None:
            return float(np.linalg.norm(self._teme[0]))
        return float(np.linalg.norm(self.state.r_m))

    def local_period(self) -> float:
        """Circular period at the initial radius, s: the orbit's own time scale."""
        return 2 * math.pi * math.sqrt(self.initial_radius() ** 3 / MU_EARTH)


# ---------------------------------------------------------------- attitude, environment, model, integrator


class Attitude(Strict):
    reference: Literal["lvlh", "eci"] = Field(
        "lvlh", description="Frame the initial angles are relative to."
    )
    yaw_deg: Angle = 0.0
    pitch_deg: Angle = 0.0
    roll_deg: Angle = 0.0
    rate_rad_s: Vec3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0],
        description="Initial body rate relative to ECI, body axes, rad/s, at most 10 per axis.",
    )

    @field_validator("rate_rad_s")
    @classmethod
    def _bounded(cls, v: list[float]) -> list[float]:
        for k, x in enumerate(v):
            if abs(x) > MAX_RATE_RAD_S:
                raise Rule(
                    f"must be at most {MAX_RATE_RAD_S:g} rad/s in magnitude",
                    k,
                    code="less_than_equal",
                    params={"limit": MAX_RATE_RAD_S},
                )
        return v


class Zonal(Strict):
    zonal: int = Field(ge=2, le=6, description="Zonal harmonics J2..Jn up to this degree.")


class Environment(Strict):
    gravity: Literal["point_mass"] | Zonal | GravityField = Field(
        "point_mass",
        description="point_mass, {zonal: 2..6} (about the inertial z axis, the thesis's world), or "
        "{field: egm2008, degree: 2..120, order: 0..degree} (in the Earth-fixed frame).",
    )
    gravity_gradient: bool = Field(True, description="Gravity-gradient torque.")
    third_bodies: Annotated[list[Literal["sun", "moon"]], Field(max_length=2)] = Field(
        default_factory=list,
        description="The Sun and the Moon as point masses (analytic ephemerides).",
    )
    drag: Drag | None = Field(None, description="Atmospheric drag, force and torque (null: none).")
    srp: Srp | None = Field(
        None, description="Solar radiation pressure, force and torque (null: none)."
    )
    magnetic: Magnetic | None = Field(
        None, description="The geomagnetic field: B in body axes and the residual-dipole torque."
    )
    update_s: Annotated[float, Field(ge=0.0, le=60.0, allow_inf_nan=False)] | None = Field(
        None,
        description="How often the field beyond J2 is evaluated along the orbit, s (the density, Sun, Moon and B "
        "every 10 update_s, the attitude-dependent loads at most every update_s/10); between, they are extrapolated "
        "(docs/environment.md). null: chosen from the field's degree and the orbit (4.5 s for degree 20 at 500 km). "
        "0: every evaluation.",
    )

    @field_validator("third_bodies")
    @classmethod
    def _unique(cls, v: list[str]) -> list[str]:
        if len(set(v)) != len(v):
            raise Rule("must not name a body twice", code="listed_twice")
        return v

    eop: Annotated[str, Field(min_length=1, max_length=4096)] | None = Field(
        None,
        description="An IERS Earth orientation file (finals2000A, EOP 20 C04, or either as the IERS CSV; at most "
        "16 MB): UT1 − UTC and polar motion. A relative path is taken from the scenario file's folder. Without one UT1 − UTC and "
        "polar motion are 0 (docs/models.md says what that costs).",
    )
    # The file's values, parsed once at validation for the compiler.
    _eop: Any = PrivateAttr(None)

    @field_validator("eop")
    @classmethod
    def _eop_file(cls, v: str | None, info: ValidationInfo) -> str | None:
        if v is None:
            return v
        from pathlib import Path

        p = Path(v).expanduser()
        base = (info.context or {}).get("base_dir")
        if not p.is_absolute() and base is not None:
            p = Path(base) / p
        try:
            read_eop(p)
        except EopError as e:
            raise Rule(f"{v}: {e}", code="file_unreadable") from None
        return str(p.resolve())

    def eop_table(self):
        """The parsed EOP file, or None."""
        if self.eop is None:
            return None
        if self._eop is None:
            self._eop = read_eop(self.eop)
        return self._eop

    @field_validator("gravity", mode="before")
    @classmethod
    def _gravity(cls, v: Any, info: ValidationInfo) -> Any:
        # Checked here so the message does not list both branches of the union.
        if v == "point_mass" or isinstance(v, (Zonal, GravityField)):
            return v
        if isinstance(v, dict) and "zonal" not in v:
            return validate_branch(GravityField, v, info)
        if isinstance(v, dict):
            extra = set(v) - {"zonal"}
            if extra:
                raise Rule("unknown field", sorted(extra)[0], code="unknown_field")
            n = v.get("zonal")
            if isinstance(n, bool) or not isinstance(n, int) or not 2 <= n <= 6:
                raise Rule("must be an integer from 2 to 6", "zonal", code="zonal_degree")
            return v
        raise Rule(
            "must be point_mass, {zonal: 2..6} or {field: egm2008, degree, order}",
            code="gravity_choice",
        )

    def zonal_degree(self) -> int:
        return self.gravity.zonal if isinstance(self.gravity, Zonal) else 0

    def field(self) -> GravityField | None:
        return self.gravity if isinstance(self.gravity, GravityField) else None

    def is_real(self) -> bool:
        """Whether any force beyond the thesis's world (point mass, zonal terms, gravity gradient) is on."""
        return bool(self.field() or self.third_bodies or self.drag or self.srp or self.magnetic)


class Model(Strict):
    attitude: Literal["nonlinear", "thesis_linear", "none"] = Field(
        "nonlinear",
        description="nonlinear: coupled rigid body; thesis_linear: the thesis's model as published; none: the orbit "
        "alone (3 DOF: forces that need no attitude, thrust along the firing thrusters' body axes taken as inertial).",
    )


class Integrator(Strict):
    method: Literal["dop853", "dopri5", "rk4"] = "dop853"
    rtol: Annotated[float, Field(ge=1e-14, le=1e-3, allow_inf_nan=False)] = Field(
        1e-10, description="Relative tolerance of the adaptive methods."
    )
    step_s: Step | None = Field(
        None,
        description="rk4: the fixed step (required); adaptive: first step. s, from 1e-6 to 30 days.",
    )
    max_step_s: Step | None = Field(
        None, description="Largest adaptive step, s, from 1e-6 (null: unbounded)."
    )

    @model_validator(mode="after")
    def _rk4_step(self) -> Integrator:
        if self.method == "rk4" and self.step_s is None:
            raise Rule("rk4 needs step_s (its fixed step, s)", "step_s", code="rk4_needs_step")
        return self


# ---------------------------------------------------------------- the scenario


class Scenario(Strict):
    """A complete simulation: vehicle, thrusters, firings, initial orbit and attitude, models."""

    name: Annotated[str, Field(min_length=1, max_length=120)] = "untitled"
    duration_s: _bounded(MIN_DURATION_S, MAX_DURATION_S) = Field(
        10.0, description="Simulated time, s, from 0.001 to 30 days."
    )
    output_step_s: Step = Field(
        0.01,
        description="Time between output rows, s, from 1e-6 to duration_s (at most 200,000 rows).",
    )
    spacecraft: Spacecraft = Field(default_factory=Spacecraft)
    thrusters: Thrusters = Field(default_factory=Thrusters)
    firings: Annotated[list[Firing], Field(max_length=MAX_FIRINGS)] = Field(
        default_factory=list,
        description="When each thruster fires (at most 10,000 firings). Over the schedule the thrusters on at "
        "once may push the vehicle at most 100 m/s² (thrust / mass), the Δv is at most 100 km/s, the propellant "
        "leaves at least 0.001 kg, and the spin they add must keep the run within the step estimate "
        "(docs/scenario.md).",
    )
    orbit: Orbit = Field(default_factory=lambda: Orbit(circular=Circular()))
    attitude: Attitude = Field(default_factory=Attitude)
    environment: Environment = Field(default_factory=Environment)
    model: Model = Field(default_factory=Model)
    integrator: Integrator = Field(default_factory=Integrator)
    control: Control | None = Field(
        None, description="Closed-loop attitude control with the thrusters (docs/control.md)."
    )
    output: Output = Field(default_factory=Output, description="Optional output columns.")

    @model_validator(mode="after")
    def _cross_field(self) -> Scenario:
        if self.output_step_s > self.duration_s:
            raise Rule(
                "must not exceed duration_s",
                "output_step_s",
                code="at_most_field",
                params={"other": "duration_s"},
            )
        too_many = too_many_rows(self.duration_s, self.output_step_s)
        if too_many is not None:
            raise too_many
        checks.run("eop_span", self)
        self._check_environment()
        if (
            self.thrusters.ramp_up_s or self.thrusters.ramp_down_s
        ) and self.model.attitude != "nonlinear":
            raise Rule(
                "valve ramps need model.attitude: nonlinear",
                "thrusters",
                "ramp_up_s",
                code="needs_nonlinear",
            )
        self._check_ramps()
        spans = self._check_firings()
        # The thrust and spin bounds, then the step estimate (engine/cost.py).
        checks.run("cost", self, spans)
        if self.control is not None:
            self._check_control()
        return self

    def _check_ramps(self) -> None:
        """A ramp the run's time arithmetic cannot resolve is certainly a slip (limits.py)."""
        shortest = shortest_ramp_s(self.duration_s)
        for name in ("ramp_up_s", "ramp_down_s"):
            x = getattr(self.thrusters, name)
            if 0.0 < x < shortest:
                raise Rule(
                    f"{x:g} s is shorter than a run of duration_s = {self.duration_s:g} s resolves: give 0 (an "
                    f"instant valve) or at least {shortest:.3g} s (16 ε × duration_s, docs/scenario.md)",
                    "thrusters",
                    name,
                    code="ramp_too_short",
                    params={"limit_s": shortest, "duration_s": self.duration_s},
                )

    def _check_environment(self) -> None:
        env, orbit_only = self.environment, self.model.attitude == "none"
        if env.is_real() and self.model.attitude == "thesis_linear":
            raise Rule(
                "the real environment (field, third bodies, drag, SRP, magnetic) needs model.attitude: nonlinear "
                "or none",
                "model",
                "attitude",
                code="env_needs_attitude_model",
            )
        for name, force in (("drag", env.drag), ("srp", env.srp)):
            if orbit_only and force is not None and force.shape == "facets":
                raise Rule(
                    "facets need the attitude: with model.attitude none give {cannonball: {...}}",
                    "environment",
                    name,
                    "shape",
                    code="facets_need_attitude",
                )
        if env.drag is not None and isinstance(env.drag.space_weather, SpaceWeatherFile):
            lo, hi = run_span_mjd(self.orbit.epoch, self.duration_s)
            try:
                env.drag.space_weather.table().table_spec(lo, hi)
            except SpaceWeatherError as e:
                raise Rule(
                    str(e),
                    "environment",
                    "drag",
                    "space_weather",
                    "file",
                    code="space_weather_file",
                ) from None
        if env.magnetic is not None:
            # The core takes the field's coefficients at the run's middle year.
            first, last = IGRF_YEARS
            mid = decimal_year(self.orbit.epoch) + 0.5 * self.duration_s / (365.25 * 86400.0)
            if not first <= mid <= last:
                raise Rule(
                    f"puts the run (its middle, year {mid:.2f}) outside IGRF-14's years, {first:g} to {last:g}: "
                    "environment.magnetic has no field then",
                    "orbit",
                    "epoch",
                    code="igrf_years",
                    params={"year": round(mid, 2), "first": first, "last": last},
                )
        if self.spacecraft.facets and not (env.drag or env.srp):
            raise Rule(
                "panels act only through drag or SRP: turn one on in environment",
                "spacecraft",
                "facets",
                code="panels_need_drag_or_srp",
            )
        if orbit_only and self.control is not None:
            raise Rule(
                "needs the attitude: model.attitude none propagates the orbit alone",
                "control",
                code="control_needs_attitude",
            )

    def _check_control(self) -> None:
        c = self.control
        if self.model.attitude != "nonlinear":
            raise Rule(
                "needs model.attitude: nonlinear (the thesis's model has no quaternion to control)",
                "control",
                code="needs_nonlinear",
            )
        c.check_explicit_gains(list(np.diag(self.spacecraft.inertia_b())))
        if c.law != "external":
            checks.run("controllable", self)
        if self.thrusters.min_on_time_s > c.period_s():
            raise Rule(
                f"is longer than the control period (1/rate_hz = {c.period_s():g} s)",
                "thrusters",
                "min_on_time_s",
                code="longer_than_period",
                params={"period_s": c.period_s()},
            )
        # Every period starts a segment, and the integrator takes at least a step a segment: more
        # periods than the core's step limit certainly stop the run (the valves' closes add up to
        # one segment per thruster a period, a bound that warns: cost.warnings).
        ticks = self.duration_s * c.rate_hz
        if ticks > CORE_MAX_STEPS:
            raise Rule(
                f"gives {ticks:,.0f} control periods (duration_s × rate_hz), each at least one integration step: "
                f"beyond the core's limit of {CORE_MAX_STEPS:,} steps; shorten duration_s or lower rate_hz",
                "control",
                "rate_hz",
                code="control_periods",
                params={"periods": ticks, "limit": CORE_MAX_STEPS},
            )

    def _check_firings(self) -> dict[int, list[tuple[float, float]]]:
        """The merged firing spans of each thruster."""
        ids = set(self.thrusters.ids())
        on: dict[int, list[tuple[float, float]]] = {}
        for k, f in sorted(enumerate(self.firings), key=lambda kf: kf[1].start_s):
            if f.thruster not in ids:
                raise Rule(
                    f"thruster {f.thruster} does not exist ({self.thrusters.describe_ids()})",
                    "firings",
                    k,
                    "thruster",
                    code="no_such_thruster",
                    params={"thruster": f.thruster},
                )
            if f.start_s > self.duration_s - MIN_FIRING_S:
                raise Rule(
                    f"starts at or after the end of the run (duration_s = {self.duration_s:g}; "
                    f"a firing must start at least {MIN_FIRING_S:g} s before it)",
                    "firings",
                    k,
                    "start_s",
                    code="firing_after_end",
                    params={"duration_s": self.duration_s, "min_s": MIN_FIRING_S},
                )
            # Sorted by start: a firing that starts before the last one of its thruster ends
            # extends it (overlaps merge).
            spans = on.setdefault(f.thruster, [])
            end = min(f.end_s, self.duration_s)
            if spans and f.start_s <= spans[-1][1]:
                spans[-1] = (spans[-1][0], max(spans[-1][1], end))
            else:
                spans.append((f.start_s, end))
        on = self._failed(on)
        propellant = 0.0
        for tid, spans in on.items():
            thrust, isp = self.thrusters.thrust_of(tid), self.thrusters.by_id(tid)[1]
            if isp is not None:
                propellant += thrust * sum(b - a for a, b in spans) / (isp * G0)
        final_mass = self.spacecraft.mass_kg - propellant
        if final_mass < MIN_MASS_KG:
            raise Rule(
                f"would burn {propellant:.4g} kg of propellant, leaving less than {MIN_MASS_KG:g} kg of the "
                f"spacecraft.mass_kg = {self.spacecraft.mass_kg:g} (shorten the firings or raise isp_s)",
                "firings",
                code="propellant",
                params={"propellant_kg": propellant, "min_kg": MIN_MASS_KG},
            )
        return on

    def _failed(
        self, on: dict[int, list[tuple[float, float]]]
    ) -> dict[int, list[tuple[float, float]]]:
        """The firing spans as failed valves deliver them: cut at a stuck-off valve's time, and
        a stuck-on valve firing from its time to the end."""
        for f in self.thrusters.failures:
            if f.at_s >= self.duration_s:
                continue
            spans = [(a, min(b, f.at_s)) for a, b in on.get(f.thruster, []) if a < f.at_s]
            if f.stuck == "on":
                spans.append((f.at_s, self.duration_s))
                merged: list[tuple[float, float]] = []
                for a, b in sorted(spans):
                    if merged and a <= merged[-1][1]:
                        merged[-1] = (merged[-1][0], max(merged[-1][1], b))
                    else:
                        merged.append((a, b))
                spans = merged
            if spans:
                on[f.thruster] = spans
            else:
                on.pop(f.thruster, None)
        return on

    # -------------------------------------------------------------- I/O and compilation

    @classmethod
    def from_dict(cls, data: Any) -> Scenario:
        from impulso.scenario.io import scenario_from_data  # io imports models (and yaml)

        return scenario_from_data(data)

    @classmethod
    def from_yaml(cls, text: str) -> Scenario:
        from impulso.scenario.io import scenario_from_text

        return scenario_from_text(text)

    @classmethod
    def from_file(cls, path: Any) -> Scenario:
        from impulso.scenario.io import scenario_from_file

        return scenario_from_file(path)

    def to_dict(self) -> dict:
        """Plain JSON-ready data with every field, defaults included (the resolved scenario)."""
        return self.model_dump(mode="json")

    def to_yaml(self) -> str:
        from impulso.scenario.io import scenario_to_yaml

        return scenario_to_yaml(self)

    def to_json(self, indent: int | None = 2) -> str:
        return self.model_dump_json(indent=indent)

    def sha256(self) -> str:
        """Hash of the resolved scenario's canonical JSON: the same scenario, the same hash."""
        from impulso.scenario.io import scenario_hash

        return scenario_hash(self)

    def warnings(self) -> list:
        """What the run will not model although the scenario is valid (`FieldIssue`s)."""
        return checks.run("warnings", self)

    def compile(self) -> dict:
        """The resolved numeric problem `impulso-core` takes (crates/impulso-core/src/spec/, schema/problem.schema.json)."""
        return checks.run("compile", self)

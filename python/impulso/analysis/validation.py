"""Validation cases with closed-form answers (docs/validation.md: the thesis's numbers and the
closed-form cases), run through `simulate`.

Each case builds small scenarios, runs them (all cases together, in parallel, in one core call)
and compares a measured figure with its closed form. Tolerances follow from the integrator's
relative tolerance (`RTOL`) or from the closed form's own approximation, as each check says.
`impulso validate` prints the table; `tests/validation` asserts every check passes.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np

from impulso import presets
from impulso.constants import J_EARTH, MU_EARTH, R_EARTH
from impulso.engine.maneuver import post_impulse_orbit
from impulso.environment.earth_orientation import erfa_dcm_itrf_from_gcrf, tabulate
from impulso.environment.eop import Eop
from impulso.native import core
from impulso.scenario import Scenario
from impulso.simulate import simulate_many

RTOL = 1e-10
# Global error of an adaptive run over the few hundred steps of these cases: a few hundred
# local errors of size rtol at most. Checks on integrated quantities allow GROWTH * rtol.
GROWTH = 1e3


@dataclass(frozen=True)
class Check:
    name: str
    expected: float
    got: float
    tolerance: float  # on |got − expected|, in `unit`
    unit: str = ""
    basis: str = ""  # where the tolerance comes from

    @property
    def error(self) -> float:
        return abs(self.got - self.expected)

    @property
    def passed(self) -> bool:
        return bool(self.error <= self.tolerance)

    def to_dict(self) -> dict:
        return asdict(self) | {"error": self.error, "passed": self.passed}


@dataclass(frozen=True)
class Case:
    name: str
    scenarios: list[Scenario]
    evaluate: Callable[[list], list[Check]]


def n_circular(altitude_m: float) -> float:
    return math.sqrt(MU_EARTH / (R_EARTH + altitude_m) ** 3)


def scenario(name: str, **sections) -> Scenario:
    """The thesis defaults (no firings, dop853 at RTOL) with `sections` replaced."""
    data = {"name": name, "integrator": {"method": "dop853", "rtol": RTOL}}
    data.update(sections)
    return Scenario.from_dict(data)


# ---------------------------------------------------------------- the thesis's numbers: its pulse


def thesis_pulse() -> Case:
    s = presets.get("thesis")

    def evaluate(results) -> list[Check]:
        (r,) = results
        c = r.columns
        ref = post_impulse_orbit(R_EARTH + 1e6, 0.01, 0.0)
        da = float(c["a_m"][-1] - c["a_m"][0])
        f = r.summary["final"]
        t0 = 2 * math.pi * math.sqrt(float(c["a_m"][0]) ** 3 / MU_EARTH)
        rate_tol = GROWTH * RTOL * 0.3
        # Thrust direction: the body turns up to 0.0075 rad during the pulse and the LVLH frame
        # 0.005 rad before it; the cos losses (~3e-5) bound the along-track Δv, hence Δa, to 1e-3 m.
        return [
            Check(
                "thesis pulse: pitch rate change",
                -0.3,
                float(c["wy_rad_s"][-1]),
                rate_tol,
                "rad/s",
                "1e3·rtol",
            ),
            Check(
                "thesis pulse: yaw rate change",
                -0.3,
                float(c["wz_rad_s"][-1]),
                rate_tol,
                "rad/s",
                "1e3·rtol",
            ),
            Check(
                "thesis pulse: roll rate (none)",
                0.0,
                float(c["wx_rad_s"][-1]),
                rate_tol,
                "rad/s",
                "1e3·rtol",
            ),
            Check(
                "thesis pulse: Δv",
                0.01,
                float(r.stats["delta_v_m_s"]),
                GROWTH * RTOL * 0.01,
                "m/s",
                "1e3·rtol",
            ),
            Check(
                "thesis pulse: V0",
                7350.1386,
                float(c["speed_m_s"][0]),
                5e-5,
                "m/s",
                "printed rounding",
            ),
            Check("thesis pulse: period T", 6307.119, t0, 5e-4, "s", "printed rounding"),
            Check("thesis pulse: Δa", ref.delta_a_m, da, 1e-3, "m", "thrust turns ≤ 0.0075 rad"),
            Check(
                "thesis pulse: e",
                ref.e,
                float(c["e"][-1]),
                2e-4 * ref.e,
                "",
                "thrust turns ≤ 0.0075 rad",
            ),
            # The thesis prints 1000.0402 km and 1000.0000 km; the corrected post-impulse orbit
            # (docs/models.md) gives the unrounded values. Apogee and perigee move by 2·Δa's
            # and by e·a's error, so 2e-3 m bounds both.
            Check(
                "thesis pulse: apogee altitude",
                ref.apogee_altitude_m,
                float(f["apogee_altitude_m"]),
                2e-3,
                "m",
                "2 × Δa's",
            ),
            Check(
                "thesis pulse: perigee altitude",
                ref.perigee_altitude_m,
                float(f["perigee_altitude_m"]),
                2e-3,
                "m",
                "2 × Δa's",
            ),
            Check(
                "thesis pulse: apogee altitude (printed)",
                1000.0402,
                float(f["apogee_altitude_m"]) / 1e3,
                5e-5,
                "km",
                "printed rounding",
            ),
        ]

    return Case("thesis pulse", [s], evaluate)


# ---------------------------------------------------------------- closed forms: attitude, torque-free


def torque_free_axisymmetric() -> Case:
    i1, i3, w1, w3 = 0.02, 0.03, 0.1, 0.5
    lam = (i3 - i1) / i1 * w3
    s = scenario(
        "validation-axisymmetric",
        duration_s=20.0,
        output_step_s=0.01,
        spacecraft={"mass_kg": 5.0, "inertia_kgm2": [i1, i1, i3]},
        attitude={"rate_rad_s": [w1, 0.0, w3]},
        environment={"gravity": "point_mass", "gravity_gradient": False},
    )

    def evaluate(results) -> list[Check]:
        c = results[0].columns
        # Euler: (ωx, ωy) turns about body z at λ = (I3 − I1)/I1 · ω3.
        phase = np.unwrap(np.arctan2(c["wy_rad_s"], c["wx_rad_s"]))
        got = float((phase[-1] - phase[0]) / (c["t_s"][-1] - c["t_s"][0]))
        return [
            Check(
                "torque-free axisymmetric: precession rate",
                lam,
                got,
                GROWTH * RTOL * lam * 10,
                "rad/s",
                "1e4·rtol",
            )
        ]

    return Case("torque-free axisymmetric", [s], evaluate)


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Rows of body vectors `v` into ECI by rows of scalar-first quaternions `q`."""
    w, x, y, z = q.T
    u = np.stack([x, y, z], axis=1)
    t = 2.0 * np.cross(u, v)
    return v + w[:, None] * t + np.cross(u, t)


def torque_free_conservation() -> Case:
    inertia = np.array([0.02, 0.03, 0.04])
    s = scenario(
        "validation-conservation",
        duration_s=30.0,
        output_step_s=0.05,
        spacecraft={"mass_kg": 5.0, "inertia_kgm2": inertia.tolist()},
        attitude={"rate_rad_s": [0.3, 0.05, 0.2]},
        environment={"gravity": "point_mass", "gravity_gradient": False},
    )

    def evaluate(results) -> list[Check]:
        c = results[0].columns
        w = np.stack([c["wx_rad_s"], c["wy_rad_s"], c["wz_rad_s"]], axis=1)
        q = np.stack([c["qw"], c["qx"], c["qy"], c["qz"]], axis=1)
        energy = 0.5 * np.sum(inertia * w * w, axis=1)
        h_eci = quat_rotate(q, inertia * w)
        de = float(np.max(np.abs(energy / energy[0] - 1)))
        dh = float(np.max(np.linalg.norm(h_eci - h_eci[0], axis=1)) / np.linalg.norm(h_eci[0]))
        tol = GROWTH * RTOL * 10
        return [
            Check(
                "torque-free triaxial: kinetic energy drift", 0.0, de, tol, "relative", "1e4·rtol"
            ),
            Check(
                "torque-free triaxial: inertial momentum drift",
                0.0,
                dh,
                tol,
                "relative",
                "1e4·rtol",
            ),
        ]

    return Case("torque-free conservation", [s], evaluate)


# ---------------------------------------------------------------- closed forms: orbit


def kepler_solve(m: np.ndarray, e: float) -> np.ndarray:
    ecc = m.copy()
    for _ in range(50):
        ecc = ecc - (ecc - e * np.sin(ecc) - m) / (1 - e * np.cos(ecc))
    return ecc


def kepler_orbit() -> Case:
    a, e, inc, raan, argp = 8000e3, 0.1, 30.0, 40.0, 60.0
    period = 2 * math.pi * math.sqrt(a**3 / MU_EARTH)
    s = scenario(
        "validation-kepler",
        duration_s=period,
        output_step_s=period / 100,
        orbit={
            "keplerian": {
                "a_km": a / 1e3,
                "e": e,
                "i_deg": inc,
                "raan_deg": raan,
                "argp_deg": argp,
                "nu_deg": 0.0,
            }
        },
        environment={"gravity": "point_mass", "gravity_gradient": False},
    )

    def evaluate(results) -> list[Check]:
        c = results[0].columns
        t = np.asarray(c["t_s"])
        ecc = kepler_solve(2 * np.pi * t / period, e)
        nu = 2 * np.arctan2(math.sqrt(1 + e) * np.sin(ecc / 2), math.sqrt(1 - e) * np.cos(ecc / 2))
        k = core()
        exact = np.array(
            [
                k.keplerian_to_state(
                    MU_EARTH,
                    a,
                    e,
                    math.radians(inc),
                    math.radians(raan),
                    math.radians(argp),
                    float(x),
                )[0]
                for x in nu
            ]
        )
        r = np.stack([c["x_m"], c["y_m"], c["z_m"]], axis=1)
        v = np.stack([c["vx_m_s"], c["vy_m_s"], c["vz_m_s"]], axis=1)
        err = float(np.max(np.linalg.norm(r - exact, axis=1)))
        energy = 0.5 * np.sum(v * v, axis=1) - MU_EARTH / np.linalg.norm(r, axis=1)
        h = np.linalg.norm(np.cross(r, v), axis=1)
        return [
            Check(
                "two-body: position vs Kepler's equation",
                0.0,
                err,
                GROWTH * RTOL * a,
                "m",
                "1e3·rtol·a",
            ),
            Check(
                "two-body: period return",
                0.0,
                float(np.linalg.norm(r[-1] - r[0])),
                GROWTH * RTOL * a,
                "m",
                "1e3·rtol·a",
            ),
            Check(
                "two-body: energy drift",
                0.0,
                float(np.max(np.abs(energy / energy[0] - 1))),
                GROWTH * RTOL,
                "relative",
                "1e3·rtol",
            ),
            Check(
                "two-body: angular momentum drift",
                0.0,
                float(np.max(np.abs(h / h[0] - 1))),
                GROWTH * RTOL,
                "relative",
                "1e3·rtol",
            ),
        ]

    return Case("Kepler orbit", [s], evaluate)


def j2_raan_drift() -> Case:
    days = 2.0
    inc = 51.64
    s = scenario(
        "validation-j2",
        duration_s=days * 86400,
        output_step_s=60.0,
        orbit={"circular": {"altitude_km": 500.0, "inclination_deg": inc}},
        environment={"gravity": {"zonal": 2}, "gravity_gradient": False},
    )

    def evaluate(results) -> list[Check]:
        c = results[0].columns
        r = np.stack([c["x_m"], c["y_m"], c["z_m"]], axis=1)
        v = np.stack([c["vx_m_s"], c["vy_m_s"], c["vz_m_s"]], axis=1)
        h = np.cross(r, v)
        raan = np.unwrap(np.arctan2(h[:, 0], -h[:, 1]))
        slope = float(np.polyfit(c["t_s"], raan, 1)[0])
        # Secular theory uses mean elements: the run's averages of the osculating ones.
        a, e, i = (
            float(np.mean(c["a_m"])),
            float(np.mean(c["e"])),
            math.radians(float(np.mean(c["i_deg"]))),
        )
        p = a * (1 - e * e)
        n = math.sqrt(MU_EARTH / a**3)
        expected = -1.5 * n * J_EARTH[0] * (R_EARTH / p) ** 2 * math.cos(i)
        return [
            Check(
                "J2: RAAN drift rate",
                math.degrees(expected) * 86400,
                math.degrees(slope) * 86400,
                abs(math.degrees(expected) * 86400) * 5e-3,
                "deg/day",
                "first-order secular theory: O(J2) ≈ 0.5%",
            )
        ]

    return Case("J2 RAAN drift", [s], evaluate)


def gravity_gradient_libration() -> Case:
    inertia = [0.04, 0.05, 0.02]  # Iy > Ix > Iz: the stable (Lagrange) configuration
    n = n_circular(500e3)
    wp = n * math.sqrt(3 * (inertia[0] - inertia[2]) / inertia[1])
    period = 2 * math.pi / wp
    theta0 = 2.0
    s = scenario(
        "validation-libration",
        duration_s=3.2 * period,
        output_step_s=2.0,
        spacecraft={"mass_kg": 5.0, "inertia_kgm2": inertia},
        orbit={"circular": {"altitude_km": 500.0}},
        attitude={"reference": "lvlh", "pitch_deg": theta0, "rate_rad_s": [0.0, -n, 0.0]},
        environment={"gravity": "point_mass", "gravity_gradient": True},
    )

    def evaluate(results) -> list[Check]:
        c = results[0].columns
        t, th = np.asarray(c["t_s"]), np.asarray(c["pitch_deg"])
        k = np.nonzero((th[:-1] > 0) & (th[1:] <= 0))[0]  # downward zero crossings
        tc = t[k] - th[k] * (t[k + 1] - t[k]) / (th[k + 1] - th[k])
        got = float(np.mean(np.diff(tc))) if len(tc) >= 2 else float("nan")
        # Finite amplitude lengthens the period by θ0²/4 (θ0 in rad): 3e-4 at 2°.
        tol = period * (math.radians(theta0) ** 2 / 4 + 2e-4)
        return [
            Check(
                "gravity-gradient pitch libration period",
                period,
                got,
                tol,
                "s",
                "small-angle: θ0²/4",
            )
        ]

    return Case("gravity-gradient libration", [s], evaluate)


def along_track_thrust() -> Case:
    altitude, mass, thrust, burn = 1000e3, 5.0, 0.01, 600.0
    n = n_circular(altitude)
    s = scenario(
        "validation-along-track",
        duration_s=burn,
        output_step_s=1.0,
        spacecraft={"mass_kg": mass, "size_m": [0.1, 0.1, 0.1]},
        thrusters={"layout": "cube8", "thrust_N": thrust},
        firings=[
            {"thruster": 1, "start_s": 0.0, "end_s": burn},
            {"thruster": 2, "start_s": 0.0, "end_s": burn},
        ],
        orbit={"circular": {"altitude_km": altitude / 1e3}},
        attitude={
            "reference": "lvlh",
            "rate_rad_s": [0.0, -n, 0.0],
        },  # held in LVLH: thrust along-track
    )

    def evaluate(results) -> list[Check]:
        c = results[0].columns
        a0 = float(c["a_m"][0])
        f = 2 * thrust / mass
        # da/dt = 2 a^{3/2} f / sqrt(mu), integrated: a^{-1/2} falls linearly.
        a_exact = (a0**-0.5 - f * burn / math.sqrt(MU_EARTH)) ** -2
        expected = a_exact - a0
        got = float(c["a_m"][-1]) - a0
        return [
            Check(
                "constant along-track thrust: Δa",
                expected,
                got,
                1e-3 * expected,
                "m",
                "circular-orbit da/dt: O(e) ≈ 1e-3",
            )
        ]

    return Case("along-track thrust", [s], evaluate)


def impulsive_limit() -> Case:
    widths = (1.0, 0.1, 0.01)
    dv, mass, altitude = 0.01, 5.0, 1000e3
    scenarios = [
        scenario(
            f"validation-impulse-{w:g}s",
            duration_s=5.0,
            output_step_s=0.5,
            thrusters={"layout": "cube8", "thrust_N": dv * mass / (2 * w)},
            firings=[
                {"thruster": 1, "start_s": 0.0, "end_s": w},
                {"thruster": 2, "start_s": 0.0, "end_s": w},
            ],
            orbit={"circular": {"altitude_km": altitude / 1e3}},
        )
        for w in widths
    ]
    n = n_circular(altitude)

    def evaluate(results) -> list[Check]:
        ref = post_impulse_orbit(R_EARTH + altitude, dv, 0.0)
        out = []
        for w, r in zip(widths, results):
            got = float(r.columns["a_m"][-1] - r.columns["a_m"][0])
            # The inertially fixed thrust falls behind the turning velocity by n·t: a cos loss
            # of (n w)²/6 on average, plus the integrator's share.
            tol = ref.delta_a_m * ((n * w) ** 2 / 6 + GROWTH * RTOL) + 1e-6
            out.append(
                Check(
                    f"impulsive limit: Δa, {w:g} s pulse",
                    ref.delta_a_m,
                    got,
                    tol,
                    "m",
                    "(n·w)²/6 + 1e3·rtol",
                )
            )
        return out

    return Case("impulsive limit", scenarios, evaluate)


def earth_orientation() -> Case:
    """The geodetic columns of a run against ERFA's own GCRF → ITRF (`c2t06a`, the full IAU
    2006/2000A series) and geodetic conversion (`gc2gd`); Vallado's published ITRF → GCRF."""
    s = scenario(
        "validation-earth-orientation",
        duration_s=86400.0,
        output_step_s=3600.0,
        orbit={
            "keplerian": {
                "a_km": 6878.137,
                "e": 0.001,
                "i_deg": 97.4,
                "raan_deg": 30.0,
                "argp_deg": 0.0,
                "nu_deg": 0.0,
            },
            "epoch": "2026-03-20T00:00:00Z",
        },
        environment={"gravity": "point_mass", "gravity_gradient": False},
    )

    def evaluate(results) -> list[Check]:
        import erfa

        c = results[0].columns
        lat_err = lon_err = h_err = 0.0
        for k in range(len(c["t_s"])):
            r = erfa_dcm_itrf_from_gcrf(s.orbit.epoch, float(c["t_s"][k]), None) @ np.array(
                [c["x_m"][k], c["y_m"][k], c["z_m"][k]]
            )
            lon, lat, h = erfa.gc2gd(1, r)
            lat_err = max(lat_err, abs(c["lat_deg"][k] - math.degrees(lat)))
            lon_err = max(lon_err, abs(math.remainder(c["lon_deg"][k] - math.degrees(lon), 360.0)))
            h_err = max(h_err, abs(c["height_m"][k] - h))
        vallado = _vallado_itrf_to_gcrf_error()
        return [
            Check(
                "geodetic latitude vs ERFA (c2t06a, gc2gd)",
                0.0,
                lat_err,
                1e-9,
                "deg",
                "1e-9° (0.1 mm)",
            ),
            Check(
                "geodetic longitude vs ERFA (c2t06a, gc2gd)",
                0.0,
                lon_err,
                1e-9,
                "deg",
                "1e-9° (0.1 mm)",
            ),
            Check(
                "geodetic height vs ERFA (c2t06a, gc2gd)",
                0.0,
                h_err,
                1e-4,
                "m",
                "gc2gd's own 0.03 mm",
            ),
            Check(
                "Vallado 2004: ITRF → GCRF position",
                0.0,
                vallado,
                0.02,
                "m",
                "his mm; dX, dY left out: 8 mm",
            ),
        ]

    return Case("Earth orientation", [s], evaluate)


# Vallado, Fundamentals of Astrodynamics and Applications (4th ed.), Example 3-14 (IAU-2006/2000,
# CIO based): the instant, his EOP for it, and the ITRF and GCRF positions he prints (km).
VALLADO_EPOCH = (2004, 4, 6, 7, 51, 28, 386009)
VALLADO_R_ITRF_KM = (-1033.4793830, 7901.2952754, 6380.3565958)
VALLADO_R_GCRF_KM = (5102.508958, 6123.011401, 6378.136928)


def vallado_eop():
    """His UT1 − UTC (−0.4399619 s, falling by the LOD of 1.5563 ms a day) and pole (−0.140682″,
    0.333309″) over the days around the instant, as an EOP table."""
    mjd = np.arange(53090.0, 53112.0)
    at = 53101.0 + (7 * 3600 + 51 * 60 + 28.386009) / 86400.0
    return Eop(
        "Vallado",
        mjd,
        -0.4399619 - 0.0015563 * (mjd - at),
        np.full(mjd.size, -0.140682),
        np.full(mjd.size, 0.333309),
    )


def _vallado_itrf_to_gcrf_error() -> float:
    """|r_gcrf − Vallado's| of his example through the core, m."""
    import json
    from datetime import datetime, timezone

    spec = json.dumps(tabulate(datetime(*VALLADO_EPOCH, tzinfo=timezone.utc), 60.0, vallado_eop()))
    r, _ = core().state_gcrf_from_itrf(
        spec, 60.0, 0.0, [x * 1e3 for x in VALLADO_R_ITRF_KM], [0.0, 0.0, 0.0]
    )
    return float(np.linalg.norm(np.array(r) - np.array(VALLADO_R_GCRF_KM) * 1e3))


CASES: tuple[Callable[[], Case], ...] = (
    thesis_pulse,
    torque_free_axisymmetric,
    torque_free_conservation,
    kepler_orbit,
    j2_raan_drift,
    gravity_gradient_libration,
    along_track_thrust,
    impulsive_limit,
    earth_orientation,
)


def run_cases(only: list[str] | None = None) -> list[Check]:
    """Build every case, propagate all their scenarios in one parallel call, evaluate."""
    cases = [make() for make in CASES]
    if only:
        cases = [c for c in cases if c.name in only]
    flat = [s for c in cases for s in c.scenarios]
    results = simulate_many(flat)
    checks: list[Check] = []
    k = 0
    for c in cases:
        checks += c.evaluate(results[k : k + len(c.scenarios)])
        k += len(c.scenarios)
    return checks

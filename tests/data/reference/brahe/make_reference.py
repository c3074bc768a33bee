"""Regenerate the brahe reference orbits in this folder (see README.md beside this file).

Run with a scratch virtualenv that has brahe, not with impulso's environment:

    python3 -m venv /tmp/brahe-venv
    /tmp/brahe-venv/bin/pip install brahe==1.8.0 numpy scipy pyerfa
    /tmp/brahe-venv/bin/python tests/data/reference/brahe/make_reference.py

Every case starts from the same GCRF state at 2026-03-20T00:00:00 UTC and is propagated for one
day by brahe's NumericalOrbitPropagator; the state is written every 60 s. Nothing is downloaded:
Earth orientation is brahe's static all-zero provider (UT1 = UTC, no polar motion, no celestial
pole offsets), the Sun and Moon come from brahe's analytic low-precision series, space weather
is a static provider, and the EGM2008 coefficients are the degree-120 file compiled into brahe.

The script then integrates case 1 (point mass + J2) a second time with its own right-hand side
(scipy's DOP853, the pole of date from ERFA) and prints the one-day difference, a check that the
frames and constants stated in the headers are the ones brahe used.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import brahe as bh
import erfa
import numpy as np
import scipy
from scipy.integrate import solve_ivp

HERE = Path(__file__).resolve().parent
BRAHE_VERSION = "1.8.0"
EPOCH_UTC = (2026, 3, 20, 0, 0, 0.0)
DURATION_S = 86400.0
STEP_S = 60.0

# The orbit of a 3U CubeSat at 500 km: a, e, i, RAAN, argument of perigee, true anomaly.
A_M, ECC, INC_DEG, RAAN_DEG, ARGP_DEG, NU_DEG = 6878.137e3, 0.001, 51.6, 30.0, 40.0, 50.0
MASS_KG = 4.0
AREA_M2 = 0.03
CD = 2.2
CR = 1.5
# NRLMSISE-00's constant space weather. brahe's static provider also takes Kp and a sunspot
# number; Kp 3 is the index whose ap equivalent is 15 (Kp 3o ↔ ap 15), the sunspot number is
# not read by NRLMSISE-00.
F107 = F107A = 150.0
AP = 15.0
KP = 3.0
SUNSPOTS = 100

# Integrator: Dormand-Prince 5(4), a method for first-order systems, so velocity-dependent forces (drag) are
# evaluated at each stage's own velocity. brahe's RKN12(10) (its "high precision" preset, marked
# experimental) keeps the step's initial velocity in every stage: 1.9 m/day off in the drag
# cases. Each output time is a step end (propagate_to truncates the step), no row is interpolated.
# The same cases are run again with RKF7(8) at rtol 1e-14 for an estimate of the integration error.
RTOL = 1e-13
ATOL = 1e-10
CHECK_RTOL = 1e-14
CHECK_ATOL = 1e-12

# EGM2008 as brahe ships it (data/gravity_models/EGM2008_120.gfc, tide free, fully normalised).
EGM2008_C20 = -0.484165143790815e-03


def check_version() -> None:
    if bh.__version__ != BRAHE_VERSION:
        sys.exit(
            f"brahe {BRAHE_VERSION} expected, found {bh.__version__}: the references would not be reproduced"
        )


def set_offline_providers() -> None:
    # UT1 − UTC, xp, yp, dX, dY and LOD all zero: impulso's convention without an EOP file.
    bh.set_global_eop_provider_from_static_provider(bh.StaticEOPProvider.from_zero())
    bh.set_global_space_weather_provider(
        bh.StaticSpaceWeatherProvider.from_values(KP, AP, F107, F107A, SUNSPOTS)
    )


def epoch() -> bh.Epoch:
    y, mo, d, h, mi, s = EPOCH_UTC
    return bh.Epoch.from_datetime(y, mo, d, h, mi, s, 0.0, bh.TimeSystem.UTC)


def initial_state() -> np.ndarray:
    # brahe's element set ends with the mean anomaly; the case is given by its true anomaly.
    m_deg = bh.anomaly_true_to_mean(NU_DEG, ECC, angle_format=bh.AngleFormat.DEGREES)
    x0 = bh.state_koe_to_eci(
        np.array([A_M, ECC, INC_DEG, RAAN_DEG, ARGP_DEG, m_deg]), bh.AngleFormat.DEGREES
    )
    # Our own elements → state (Vallado, algorithm 10) as a check of brahe's conventions.
    i, raan, argp, nu = (math.radians(v) for v in (INC_DEG, RAAN_DEG, ARGP_DEG, NU_DEG))
    p = A_M * (1 - ECC**2)
    r_pqw = p / (1 + ECC * math.cos(nu)) * np.array([math.cos(nu), math.sin(nu), 0.0])
    v_pqw = math.sqrt(bh.GM_EARTH / p) * np.array([-math.sin(nu), ECC + math.cos(nu), 0.0])
    rot = rot3(-raan) @ rot1(-i) @ rot3(-argp)
    ours = np.concatenate([rot @ r_pqw, rot @ v_pqw])
    assert np.allclose(x0[:3], ours[:3], atol=1e-6) and np.allclose(x0[3:], ours[3:], atol=1e-9), (
        x0,
        ours,
    )
    return np.asarray(x0, dtype=float)


def rot1(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])


def rot3(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def egm2008(degree: int, order: int) -> bh.GravityConfiguration:
    # Serial evaluation, so the sums are added in one order on every machine.
    return bh.GravityConfiguration.spherical_harmonic(
        degree, order, bh.GravityModelType.EGM2008_120, False, bh.ParallelMode.Never
    )


def third_bodies() -> list:
    low = bh.EphemerisSource.LowPrecision
    return [
        bh.ThirdBodyConfiguration(bh.ThirdBody.SUN, low),
        bh.ThirdBodyConfiguration(bh.ThirdBody.MOON, low),
    ]


def drag(model) -> bh.DragConfiguration:
    return bh.DragConfiguration(
        model, bh.ParameterSource.value(AREA_M2), bh.ParameterSource.value(CD)
    )


def srp() -> bh.SolarRadiationPressureConfiguration:
    return bh.SolarRadiationPressureConfiguration(
        bh.ParameterSource.value(AREA_M2), bh.ParameterSource.value(CR), bh.EclipseModel.CONICAL
    )


def forces(gravity, **kw) -> bh.ForceModelConfig:
    needs_mass = "drag" in kw or "srp" in kw
    return bh.ForceModelConfig(
        gravity=gravity,
        mass=bh.ParameterSource.value(MASS_KG) if needs_mass else None,
        frame_transform=bh.FrameTransformationModel.FULL_EARTH_ROTATION,
        **kw,
    )


GRAVITY_LINES = {
    "j2": [
        "gravity: EGM2008 (brahe's EGM2008_120.gfc, tide free, fully normalised) truncated to degree 2, order 0:",
        f"  point mass + C20 only; C20 = {EGM2008_C20:.15e}, J2 = -sqrt(5) C20 = {-math.sqrt(5) * EGM2008_C20:.15e}",
    ],
    "20": [
        "gravity: EGM2008 (brahe's EGM2008_120.gfc, tide free, fully normalised) degree 20, order 20"
    ],
}
SUN_MOON = [
    "third bodies: Sun and Moon point masses, brahe EphemerisSource.LowPrecision (analytic series of",
    f"  Montenbruck & Gill 2000, section 3.3.2; no files); GM_sun = {bh.GM_SUN:.10e}, GM_moon = {bh.GM_MOON:.10e} m^3/s^2",
]
CANNON_DRAG = f"  cannonball: mass {MASS_KG} kg, area {AREA_M2} m^2, Cd {CD}"
CORO = f"  relative wind v - omega x r in the Earth-fixed frame, omega = {bh.OMEGA_EARTH!r} rad/s about the ITRF z axis"
CASES = [
    ("j2", "point mass + J2 (EGM2008 C20)", lambda: forces(egm2008(2, 0)), GRAVITY_LINES["j2"]),
    ("egm2008_20", "EGM2008 20x20", lambda: forces(egm2008(20, 20)), GRAVITY_LINES["20"]),
    (
        "egm2008_20_sun_moon",
        "EGM2008 20x20 + Sun + Moon",
        lambda: forces(egm2008(20, 20), third_body=third_bodies()),
        GRAVITY_LINES["20"] + SUN_MOON,
    ),
    (
        "harris_priester",
        "EGM2008 20x20 + Harris-Priester drag",
        lambda: forces(egm2008(20, 20), drag=drag(bh.AtmosphericModel.HARRIS_PRIESTER)),
        GRAVITY_LINES["20"]
        + [
            "drag: Harris-Priester as modified by Montenbruck & Gill 2000 (section 3.5.2), brahe's table for mean solar",
            "  activity, 100..1000 km (zero density outside), geodetic height on WGS84; exponent n = 3 (cos^n(psi/2)),",
            "  diurnal bulge lag 0.523599 rad (30 deg) east of the Sun's right ascension; the Sun from brahe's analytic",
            "  low-precision series; bulge and height from the GCRF position (brahe passes it as the 'true of date' one)",
            CANNON_DRAG,
            CORO,
        ],
    ),
    (
        "srp",
        "EGM2008 20x20 + SRP",
        lambda: forces(egm2008(20, 20), srp=srp()),
        GRAVITY_LINES["20"]
        + [
            f"srp: cannonball a = Cr (A/m) P0 (AU/|r - r_sun|)^2 (r - r_sun)/|r - r_sun|, P0 = 4.56e-6 N/m^2, AU = {bh.AU:.1f} m,",
            f"  mass {MASS_KG} kg, area {AREA_M2} m^2, Cr {CR}; Sun from brahe's analytic low-precision series",
            f"  shadow: conical (umbra and penumbra, Montenbruck & Gill 2000 section 3.4.2), Earth radius {bh.R_EARTH} m,",
            f"  Sun radius {bh.R_SUN} m; only the Earth occults",
        ],
    ),
    (
        "nrlmsise00",
        "EGM2008 20x20 + NRLMSISE-00 drag",
        lambda: forces(egm2008(20, 20), drag=drag(bh.AtmosphericModel.NRLMSISE00)),
        GRAVITY_LINES["20"]
        + [
            "drag: NRLMSISE-00 (Picone et al. 2002), brahe's port of gtd7d (total mass density with anomalous oxygen),",
            "  all 23 switches 1 (switch 9 = 1: daily Ap, not the 3-hour history), geodetic position on WGS84 from ITRF,",
            f"  local solar time = UT1 seconds/3600 + lon/15; constant space weather: F10.7 (previous day) = {F107},",
            f"  F10.7a (81-day) = {F107A}, daily Ap = every 3-hour ap = {AP} (brahe StaticSpaceWeatherProvider)",
            CANNON_DRAG,
            CORO,
        ],
    ),
]


def header(name: str, title: str, lines: list[str], ep: bh.Epoch, x0: np.ndarray, cfg) -> list[str]:
    tt_minus_utc = (ep.jd_as_time_system(bh.TimeSystem.TT) - ep.jd()) * 86400.0
    out = [
        f"brahe reference orbit: {name} ({title})",
        f"generated by tests/data/reference/brahe/make_reference.py with brahe {bh.__version__} (PyPI, MIT), numpy {np.__version__}",
        "propagator: brahe NumericalOrbitPropagator, frame GCRF (brahe's ECI), Earth-fixed forces through its",
        "  FULL_EARTH_ROTATION (IAU 2006/2000A CIO-based GCRF -> ITRF)",
        f"integrator: {cfg.method} (adaptive Dormand-Prince 5(4)), rel_tol {cfg.rel_tol:g}, abs_tol {cfg.abs_tol:g};",
        "  every output time is a step end (no interpolation)",
        f"GM = {bh.GM_EARTH!r} m^3/s^2, R = {bh.R_EARTH!r} m (EGM2008's own; also used for the initial state)",
        *lines,
        "EOP: brahe StaticEOPProvider.from_zero(): UT1 - UTC = 0, xp = yp = 0, dX = dY = 0, LOD = 0",
        f"epoch: 2026-03-20T00:00:00 UTC (TT - UTC = {tt_minus_utc:.3f} s)",
        f"initial orbit: a = {A_M} m, e = {ECC}, i = {INC_DEG} deg, RAAN = {RAAN_DEG} deg, argp = {ARGP_DEG} deg, true anomaly = {NU_DEG} deg",
        f"initial GCRF state r_m = [{float(x0[0])!r}, {float(x0[1])!r}, {float(x0[2])!r}]",
        f"                   v_m_s = [{float(x0[3])!r}, {float(x0[4])!r}, {float(x0[5])!r}]",
        f"rows: t_s since the epoch (SI seconds), GCRF position and velocity, every {STEP_S:g} s to {DURATION_S:g} s",
    ]
    return ["# " + s for s in out]


def propagate(
    ep: bh.Epoch, x0: np.ndarray, fm: bh.ForceModelConfig, cfg
) -> tuple[np.ndarray, tuple[float, float]]:
    """The rows, and the propagation's (wall-clock, CPU) seconds."""
    prop = bh.NumericalOrbitPropagator(ep, x0, cfg, fm, None)
    n = round(DURATION_S / STEP_S)
    rows = np.empty((n + 1, 7))
    rows[0] = [0.0, *x0]
    t0, c0 = time.perf_counter(), time.process_time()
    for k in range(1, n + 1):
        prop.propagate_to(ep + k * STEP_S)
        rows[k] = [k * STEP_S, *prop.current_state()[:6]]
    return rows, (time.perf_counter() - t0, time.process_time() - c0)


def write_csv(path: Path, head: list[str], rows: np.ndarray) -> None:
    with path.open("w") as f:
        f.write("\n".join(head) + "\n")
        f.write("t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s\n")
        for r in rows:
            f.write(
                f"{r[0]:.0f},{r[1]:.6f},{r[2]:.6f},{r[3]:.6f},{r[4]:.9f},{r[5]:.9f},{r[6]:.9f}\n"
            )


def check_earth_orientation(ep: bh.Epoch) -> None:
    # The rotation brahe applies to Earth-fixed forces against ERFA's IAU 2006/2000A with
    # UT1 = UTC and no polar motion: confirms the zero EOP provider is the one in use.
    jd_tt = ep.jd_as_time_system(bh.TimeSystem.TT)
    for t in (0.0, 43200.0, 86400.0):
        ours = erfa.c2t06a(jd_tt, t / 86400.0, ep.jd(), t / 86400.0, 0.0, 0.0)
        diff = np.abs(np.asarray(bh.rotation_eci_to_ecef(ep + t)) - ours).max()
        assert diff < 1e-10, (t, diff)
    print(
        f"  GCRF -> ITRF: brahe's rotation equals ERFA's c2t06a (UT1 = UTC, xp = yp = 0) to {diff:.1e}"
    )


def check_densities(ep: bh.Epoch, x0: np.ndarray) -> None:
    # brahe's propagator turns a failed NRLMSISE-00 evaluation (no space weather) into zero
    # density without a word: make sure both atmospheres give a plausible 500 km density here.
    r_ecef = bh.rotation_eci_to_ecef(ep) @ x0[:3]
    rho_msis = bh.density_nrlmsise00(ep, r_ecef)
    rho_hp = bh.density_harris_priester(x0[:3], bh.sun_position(ep))
    print(
        f"  density at the initial state: NRLMSISE-00 {rho_msis:.4e} kg/m^3, Harris-Priester {rho_hp:.4e} kg/m^3"
    )
    for rho in (rho_msis, rho_hp):
        assert 1e-14 < rho < 1e-11, rho


def independent_j2(ep: bh.Epoch, x0: np.ndarray, pole_of_date: bool) -> np.ndarray:
    """Point mass + J2 about the pole of date (the CIP from ERFA's IAU 2006/2000A, no dX, dY: the
    ITRF z axis when xp = yp = 0), or about the GCRF z axis, by scipy's DOP853."""
    mu, re, j2 = bh.GM_EARTH, bh.R_EARTH, -math.sqrt(5) * EGM2008_C20
    tt0 = ep.jd_as_time_system(bh.TimeSystem.TT) - 2451545.0  # days since J2000 TT, second part

    def pole(t: float) -> np.ndarray:
        if not pole_of_date:
            return np.array([0.0, 0.0, 1.0])
        x, y = erfa.xy06(2451545.0, tt0 + t / 86400.0)
        return np.array([x, y, math.sqrt(1 - x * x - y * y)])

    def rhs(t, s):
        r = s[:3]
        k = pole(t)
        rn = np.linalg.norm(r)
        zk = r @ k / rn
        a = -mu * r / rn**3 - 1.5 * j2 * mu * re**2 / rn**5 * (
            (1 - 5 * zk * zk) * r + 2 * zk * rn * k
        )
        return np.concatenate([s[3:], a])

    t_eval = np.arange(0.0, DURATION_S + STEP_S / 2, STEP_S)
    sol = solve_ivp(
        rhs, (0.0, DURATION_S), x0, method="DOP853", rtol=1e-12, atol=1e-9, t_eval=t_eval
    )
    assert sol.success, sol.message
    return sol.y.T


def ephemeris_sensitivity(ep: bh.Epoch, x0: np.ndarray) -> np.ndarray:
    """Point mass + J2 (GCRF z) + Sun + Moon by scipy's DOP853, once with brahe's low-precision
    series and once with ERFA's epv00 (Sun) and moon98 (Moon): the part of case 3 that depends on
    which ephemerides a propagator uses. Returns |dr| at every row."""
    mu, re, j2 = bh.GM_EARTH, bh.R_EARTH, -math.sqrt(5) * EGM2008_C20
    jd_tt = ep.jd_as_time_system(bh.TimeSystem.TT)

    def brahe_bodies(t: float):
        e = ep + t
        return np.asarray(bh.sun_position(e)), np.asarray(bh.moon_position(e))

    def erfa_bodies(t: float):
        heliocentric, _ = erfa.epv00(jd_tt, t / 86400.0)
        moon = erfa.moon98(jd_tt, t / 86400.0)
        return -np.asarray(heliocentric["p"], float) * bh.AU, np.asarray(moon["p"], float) * bh.AU

    def solve(bodies):
        def rhs(t, s):
            r = s[:3]
            rn = np.linalg.norm(r)
            zk = r[2] / rn
            a = -mu * r / rn**3 - 1.5 * j2 * mu * re**2 / rn**5 * (
                (1 - 5 * zk * zk) * r + 2 * zk * rn * np.array([0, 0, 1.0])
            )
            for rb, gm in zip(bodies(t), (bh.GM_SUN, bh.GM_MOON)):
                d = rb - r
                a += gm * (d / np.linalg.norm(d) ** 3 - rb / np.linalg.norm(rb) ** 3)
            return np.concatenate([s[3:], a])

        t_eval = np.arange(0.0, DURATION_S + STEP_S / 2, STEP_S)
        return solve_ivp(
            rhs, (0.0, DURATION_S), x0, method="DOP853", rtol=1e-12, atol=1e-9, t_eval=t_eval
        ).y.T

    s_b, m_b = brahe_bodies(0.0)
    s_e, m_e = erfa_bodies(0.0)

    def ang(u, w):
        return (
            math.degrees(math.acos(np.clip(u @ w / np.linalg.norm(u) / np.linalg.norm(w), -1, 1)))
            * 60
        )

    print(
        f"  at the epoch brahe's low-precision Sun is {ang(s_b, s_e):.1f}' from ERFA's epv00, its Moon {ang(m_b, m_e):.1f}'"
        f" and {np.linalg.norm(m_b) - np.linalg.norm(m_e):.0f} m in distance from ERFA's moon98"
    )
    return np.linalg.norm(solve(brahe_bodies)[:, :3] - solve(erfa_bodies)[:, :3], axis=1)


def main() -> None:
    check_version()
    set_offline_providers()
    ep = epoch()
    x0 = initial_state()
    cfg = (
        bh.NumericalPropagationConfig.with_method(bh.IntegrationMethod.DP54)
        .with_rel_tol(RTOL)
        .with_abs_tol(ATOL)
    )
    check = (
        bh.NumericalPropagationConfig.with_method(bh.IntegrationMethod.RKF78)
        .with_rel_tol(CHECK_RTOL)
        .with_abs_tol(CHECK_ATOL)
    )
    print(
        f"brahe {bh.__version__}, numpy {np.__version__}, scipy {scipy.__version__}, erfa {erfa.__version__}"
    )
    print(f"epoch {ep}; initial GCRF state {x0.tolist()}")
    check_earth_orientation(ep)
    check_densities(ep, x0)
    results = {}
    for name, title, make, lines in CASES:
        print(f"{name}: {title} ...", flush=True)
        rows, (wall, cpu) = propagate(ep, x0, make(), cfg)
        path = HERE / f"{name}.csv"
        write_csv(path, header(name, title, lines, ep, x0, cfg), rows)
        results[name] = rows
        dr = np.linalg.norm(rows[-1, 1:4] - results["j2"][-1, 1:4])
        print(
            f"  {len(rows)} rows in {wall:.2f} s ({cpu:.2f} s CPU) -> {path.name}; |r - r_j2| after one day {dr:.1f} m"
        )
        other, _ = propagate(ep, x0, make(), check)
        d = np.linalg.norm(other[:, 1:4] - rows[:, 1:4], axis=1)
        print(f"  integration error estimate (RKF78 rtol {CHECK_RTOL:g}): max |dr| {d.max():.1e} m")

    print(
        "independent check of case j2 (scipy DOP853, rtol 1e-12, J2 about the pole of date from ERFA):"
    )
    ref = results["j2"]
    ours = independent_j2(ep, x0, pole_of_date=True)
    d = np.linalg.norm(ours[:, :3] - ref[:, 1:4], axis=1)
    dv = np.linalg.norm(ours[:, 3:] - ref[:, 4:7], axis=1)
    print(
        f"  max |dr| over the day {d.max():.3e} m, at one day {d[-1]:.3e} m; max |dv| {dv.max():.3e} m/s"
    )
    gcrf_pole = independent_j2(ep, x0, pole_of_date=False)
    d_pole = np.linalg.norm(gcrf_pole[:, :3] - ref[:, 1:4], axis=1)
    print(
        f"  the same with J2 about the GCRF z axis instead: |dr| at one day {d_pole[-1]:.1f} m (max {d_pole.max():.1f} m)"
    )
    print(
        "sensitivity of case egm2008_20_sun_moon to the ephemerides (scipy, point mass + J2 + Sun + Moon):"
    )
    d_eph = ephemeris_sensitivity(ep, x0)
    print(
        f"  brahe low-precision vs ERFA epv00/moon98: max |dr| {d_eph.max():.2f} m, at one day {d_eph[-1]:.2f} m"
    )


if __name__ == "__main__":
    main()

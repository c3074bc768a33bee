"""The real environment through whole runs, against closed forms and geometry (docs/environment.md,
"Validation"): J2's secular rates from the field's C20, drag decay in the exponential atmosphere,
SRP's eccentricity growth, the shadow's entry and exit, the slow terms' extrapolation against
evaluating them every time, and a TLE propagated a day against SGP4 itself."""

from __future__ import annotations

import math
from datetime import datetime, timedelta, timezone

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from impulso import Scenario, simulate
from impulso.native import core

MU = 3.986004418e14
R_EQ = 6378137.0
OMEGA_EARTH = 7.292115e-5
EPOCH = "2026-03-20T00:00:00Z"  # near the March equinox: the Sun close to +x of GCRF


def scenario(**parts) -> Scenario:
    base = {
        "name": "env",
        "duration_s": 3600.0,
        "output_step_s": 60.0,
        "orbit": {"epoch": EPOCH, "circular": {"altitude_km": 500.0, "inclination_deg": 51.6}},
        "model": {"attitude": "none"},
        "environment": {"gravity": "point_mass", "gravity_gradient": False},
        "integrator": {"method": "dop853", "rtol": 1e-12},
    }
    for key, value in parts.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict) and key != "orbit":
            base[key] = {**base[key], **value}
        else:
            base[key] = value
    return Scenario.from_dict(base)


def state(res, k):
    c = res.columns
    r = np.array([c["x_m"][k], c["y_m"][k], c["z_m"][k]])
    v = np.array([c["vx_m_s"][k], c["vy_m_s"][k], c["vz_m_s"][k]])
    return r, v


def eccentricity_vector(r, v):
    return np.cross(v, np.cross(r, v)) / MU - r / np.linalg.norm(r)


def pole_frame(res) -> np.ndarray:
    """Rows of a frame whose z is the Earth's true pole at the epoch (ITRF z in GCRF)."""
    import json

    spec = json.dumps(res.problem["earth_orientation"])
    c = np.array(core().dcm_itrf_from_gcrf(spec, res.problem["duration"], 0.0))
    z = c[2]
    x = np.cross([0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    return np.array([x, np.cross(z, x), z])


def test_j2_from_the_field_gives_the_secular_rates_within_half_a_percent():
    # 30 days with EGM2008 to degree 2, order 0: the point mass and C20 only, about the true pole.
    # (Measured: 0.08 % on the node, 0.18 % on the perigee; J2's second-order terms are ~0.1 %.)
    s = scenario(
        duration_s=30 * 86400.0,
        output_step_s=600.0,
        orbit={
            "epoch": EPOCH,
            "keplerian": {
                "a_km": 6878.137,
                "e": 0.05,
                "i_deg": 51.6,
                "raan_deg": 30.0,
                "argp_deg": 40.0,
                "nu_deg": 50.0,
            },
        },
        environment={"gravity": {"field": "egm2008", "degree": 2, "order": 0}},
        integrator={"method": "dop853", "rtol": 1e-11},
    )
    res = simulate(s)
    m = pole_frame(res)
    t = res.columns["t_s"]
    raan, argp, ecc, inc = [], [], [], []
    for k in range(len(t)):
        r, v = state(res, k)
        el = core().state_to_elements(MU, list(m @ r), list(m @ v))
        raan.append(el["raan"])
        argp.append(el["argp"])
        ecc.append(el["e"])
        inc.append(el["i"])
    raan_rate = np.polyfit(t, np.unwrap(raan), 1)[0]
    argp_rate = np.polyfit(t, np.unwrap(argp), 1)[0]
    c20 = -4.84165143790815e-04  # EGM2008's normalised C20 (tide free)
    j2 = -math.sqrt(5.0) * c20
    r0, v0 = state(res, 0)
    a = core().mean_semi_major_axis(MU, R_EQ, [j2], 2, list(m @ r0), list(m @ v0))
    # The closed form is in mean elements: the mean a from the core (the osculating a averaged
    # over the J2 motion's revolutions), e and i as the run's averages (their short-period terms average out).
    e, i = float(np.mean(ecc)), float(np.mean(inc))
    n = math.sqrt(MU / a**3)
    p = a * (1 - e * e)
    k = 1.5 * n * j2 * (R_EQ / p) ** 2
    expected_raan = -k * math.cos(i)  # Vallado eq. 9-41
    expected_argp = (
        0.5 * k * (5 * math.cos(i) ** 2 - 1)
    )  # eq. 9-42 (0.75 n J2 (R/p)^2 (5 cos^2 i - 1))
    assert raan_rate == pytest.approx(expected_raan, rel=5e-3)
    assert argp_rate == pytest.approx(expected_argp, rel=5e-3)


def test_drag_decay_in_the_exponential_atmosphere_is_the_closed_form():
    # Equatorial circular orbit, point mass: the geodetic height is r − R_eq all along, so the
    # density is one band's ρ0 exp(−(h − h0)/H) (Vallado Table 8-4: 400 km, 3.725e-12, 58.515 km)
    # and da/dt = −ρ (Cd A/m) √(μa) (1 − ω_E a/v)² with the co-rotating air.
    area, cd, mass = 0.03, 2.2, 4.0
    s = scenario(
        duration_s=86400.0,
        output_step_s=3600.0,
        orbit={"epoch": EPOCH, "circular": {"altitude_km": 420.0, "inclination_deg": 0.0}},
        environment={
            "drag": {
                "atmosphere": "exponential",
                "shape": {"cannonball": {"area_m2": area, "cd": cd}},
            }
        },
        spacecraft={"mass_kg": mass},
    )
    res = simulate(s)
    b = cd * area / mass

    def rate(_t, y):
        a = y[0]
        rho = 3.725e-12 * math.exp(-((a - R_EQ) - 400e3) / 58.515e3)
        return [-rho * b * math.sqrt(MU * a) * (1 - OMEGA_EARTH * a / math.sqrt(MU / a)) ** 2]

    a0 = res.columns["a_m"][0]
    closed = solve_ivp(rate, (0, 86400.0), [a0], rtol=1e-12, atol=1e-6).y[0, -1]
    decay, expected = a0 - res.columns["a_m"][-1], a0 - closed
    assert 100.0 < expected < 1000.0  # the test sees a real decay
    # Osculating against mean: drag raises no short-period terms on a circular orbit beyond
    # 1e-5 of the decay (measured 1.4e-6); the pole's 0.14° tilt from GCRF z moves the height by
    # a few centimetres.
    assert decay == pytest.approx(expected, rel=1e-4)


def test_srp_grows_the_eccentricity_as_first_order_theory_says():
    # A circular equatorial orbit with the Sun near the orbit plane, no shadow: the averaged
    # Gauss equations give de/dt = 3/(2v) f × ĥ for a constant perturbing acceleration f.
    area, cr, mass = 0.05, 1.5, 4.0
    s = scenario(
        duration_s=86400.0,
        output_step_s=600.0,
        orbit={"epoch": EPOCH, "circular": {"altitude_km": 700.0, "inclination_deg": 0.0}},
        environment={
            "srp": {"shape": {"cannonball": {"area_m2": area, "cr": cr}}, "shadow": "none"}
        },
        spacecraft={"mass_kg": mass},
    )
    res = simulate(s)
    r0, v0 = state(res, 0)
    r1, v1 = state(res, -1)
    de = eccentricity_vector(r1, v1) - eccentricity_vector(r0, v0)
    h_hat = np.cross(r0, v0) / np.linalg.norm(np.cross(r0, v0))
    speed = np.linalg.norm(v0)
    t0 = _tt_centuries(EPOCH)
    ts = np.linspace(0.0, 86400.0, 145)
    rates = []
    for t in ts:
        u, d = core().sun_gcrf(t0 + t / 86400.0 / 36525.0)
        f = -4.56e-6 * (1.495978707e11 / d) ** 2 * cr * area / mass * np.asarray(u)
        rates.append(1.5 / speed * np.cross(f, h_hat))
    expected = np.trapezoid(np.array(rates), ts, axis=0)
    assert np.linalg.norm(expected) > 1e-7
    # First order in the perturbation and averaged over the orbit: the day's 1° of solar motion
    # and the Sun's 1e-5 rad parallax stay below 1 %.
    assert np.linalg.norm(de - expected) < 0.01 * np.linalg.norm(expected), (de, expected)


def _tt_centuries(epoch: str) -> float:
    e = datetime.fromisoformat(epoch.replace("Z", "+00:00"))
    tt = e + timedelta(seconds=69.184)  # TT − UTC in 2026: 37 leap seconds + 32.184 s
    return (tt - datetime(2000, 1, 1, 12, tzinfo=timezone.utc)).total_seconds() / 86400.0 / 36525.0


def test_the_cylindrical_shadow_starts_and_ends_where_geometry_says():
    # Umbra (cylindrical): behind the Earth and within R_eq of the Sun line.
    s = scenario(
        duration_s=6000.0,
        output_step_s=5.0,
        orbit={"epoch": EPOCH, "circular": {"altitude_km": 500.0, "inclination_deg": 0.0}},
        environment={
            "srp": {"shape": {"cannonball": {"area_m2": 0.03, "cr": 1.5}}, "shadow": "cylindrical"}
        },
    )
    res = simulate(s)
    c = res.columns
    t0 = _tt_centuries(EPOCH)
    inside = []
    for k, t in enumerate(c["t_s"]):
        r, _ = state(res, k)
        u, _ = core().sun_gcrf(t0 + t / 86400.0 / 36525.0)
        u = np.asarray(u)
        inside.append(r @ u < 0 and np.linalg.norm(np.cross(r, u)) < R_EQ)
    inside = np.array(inside)
    assert inside.any() and (~inside).any()
    assert np.array_equal(c["eclipse"] == 1.0, inside)
    assert set(np.unique(c["eclipse"])) <= {0.0, 1.0}


def test_the_conical_shadow_has_a_penumbra_of_the_suns_apparent_size():
    s = scenario(
        duration_s=6000.0,
        output_step_s=1.0,
        orbit={"epoch": EPOCH, "circular": {"altitude_km": 500.0, "inclination_deg": 0.0}},
        environment={
            "srp": {"shape": {"cannonball": {"area_m2": 0.03, "cr": 1.5}}, "shadow": "conical"}
        },
    )
    ecl = simulate(s).columns["eclipse"]
    partial = (ecl > 0) & (ecl < 1)
    # Two passages through the penumbra: the Sun's 0.53° disc crossed at the orbit's angular
    # rate seen from the limb takes about 8 s at 500 km.
    edges = np.flatnonzero(np.diff(partial.astype(int)))
    assert len(edges) == 4
    durations = edges[1::2] - edges[0::2]
    assert all(4 <= d <= 20 for d in durations), durations
    assert ecl.max() == 1.0 and ecl.min() == 0.0


def test_extrapolating_the_slow_terms_costs_less_than_the_integrators_own_error():
    # Everything on, tumbling, RK4 at 1 s over two hours: the slow terms taken every 1 s and
    # extrapolated (the stages between knots read the quadratic), against evaluating them at
    # every stage (update_s = 0). The integrator's own error at that step is estimated by
    # Richardson from a run at 0.5 s.
    env = {
        "gravity": {"field": "egm2008", "degree": 30, "order": 30},
        "third_bodies": ["sun", "moon"],
        "drag": {"atmosphere": "nrlmsise00"},
        "srp": {},
        "magnetic": {"residual_dipole_A_m2": [0.0, 0.0, 0.05]},
    }
    base = {
        "duration_s": 7200.0,
        "output_step_s": 60.0,
        "model": {"attitude": "nonlinear"},
        "attitude": {"rate_rad_s": [0.01, -0.02, 0.005]},
        "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
    }

    def run(update: float, step: float):
        return simulate(
            scenario(
                **base,
                environment={**env, "update_s": update},
                integrator={"method": "rk4", "step_s": step},
            )
        )

    exact, cached, half = run(0.0, 1.0), run(1.0, 1.0), run(0.0, 0.5)
    r_exact, r_cached, r_half = (state(x, -1)[0] for x in (exact, cached, half))
    integrator_error = np.linalg.norm(r_exact - r_half) * 16 / 15
    assert integrator_error > 1e-6  # the comparison means something
    # Measured: 2.3e-5 m against RK4's 3.3e-5 m: 8e-6 m from the update tier (mostly the shadow
    # across the penumbra's edges, a kink in time a quadratic cannot follow for one interval),
    # the rest from the density and the bodies' pulls taken every 10 s.
    assert np.linalg.norm(r_cached - r_exact) < integrator_error
    q = lambda res: np.array([res.columns[k][-1] for k in ("qw", "qx", "qy", "qz")])  # noqa: E731
    # The attitude-dependent loads are evaluated every stage in both runs.
    assert abs(abs(q(cached) @ q(exact)) - 1.0) < 1e-9


def test_the_default_tiers_cost_a_thousandth_of_the_models_smallest_choices():
    # The benchmark's regime: everything on, a body tumbling at 0.023 rad/s, RK4 at 0.1 s, the
    # default update_s (3 s for degree 30 at 500 km: the fields every 3 s, the density, Sun and
    # Moon every 30 s, the loads that follow the attitude every 0.3 s), an hour, against every
    # term evaluated at
    # every stage. What the extrapolation moves must be under a thousandth of what the model's
    # own smallest choices move: the orbit against one more degree of the field (31 for 30),
    # the attitude against the residual dipole's torque (0.05 A·m²).
    # Measured: 1.4e-4 m against 3.8 m; 3.2e-6 rad against 1.9 rad.
    env = {
        "gravity": {"field": "egm2008", "degree": 30, "order": 30},
        "third_bodies": ["sun", "moon"],
        "drag": {"atmosphere": "nrlmsise00"},
        "srp": {},
        "magnetic": {"residual_dipole_A_m2": [0.0, 0.0, 0.05]},
    }
    base = {
        "duration_s": 3600.0,
        "output_step_s": 60.0,
        "model": {"attitude": "nonlinear"},
        "attitude": {"rate_rad_s": [0.01, -0.02, 0.005]},
        "spacecraft": {"mass_kg": 4.0, "size_m": [0.1, 0.1, 0.34]},
        "integrator": {"method": "rk4", "step_s": 0.1},
    }

    def run(**environment):
        res = simulate(scenario(**base, environment=environment))
        return state(res, -1)[0], np.array([res.columns[k][-1] for k in ("qw", "qx", "qy", "qz")])

    def angle(q1, q2):
        return 2.0 * math.acos(min(1.0, abs(float(q1 @ q2))))

    r_cached, q_cached = run(**env)
    r_exact, q_exact = run(**env, update_s=0.0)
    r_degree, _ = run(
        **{**env, "gravity": {"field": "egm2008", "degree": 31, "order": 31}}, update_s=0.0
    )
    _, q_no_dipole = run(**{k: v for k, v in env.items() if k != "magnetic"}, update_s=0.0)
    assert scenario(**base, environment=env).compile()["environment"]["update"] == pytest.approx(
        3.01, abs=0.01
    )
    moved, degree = np.linalg.norm(r_cached - r_exact), np.linalg.norm(r_degree - r_exact)
    assert 0.0 < moved < 1e-3 * degree, (moved, degree)
    turned, dipole = angle(q_cached, q_exact), angle(q_no_dipole, q_exact)
    assert turned < 1e-3 * dipole, (turned, dipole)


ISS = [
    "1 25544U 98067A   24153.17509025  .00020162  00000+0  35104-3 0  9990",
    "2 25544  51.6393  34.6631 0005642 260.2910 238.1766 15.50732314456064",
]


def _sgp4_gcrf(sat, epoch, times):
    from impulso.environment.teme import gcrf_from_teme

    out = []
    for t in times:
        when = epoch + timedelta(seconds=float(t))
        jd = 2440587.5 + when.timestamp() / 86400.0
        j0 = math.floor(jd - 0.5) + 0.5
        code, r_km, v_km_s = sat.sgp4(j0, jd - j0)
        assert code == 0
        out.append(
            np.asarray(gcrf_from_teme(np.array(r_km) * 1e3, np.array(v_km_s) * 1e3, when, None)[0])
        )
    return np.array(out)


def test_a_tle_flown_a_day_stays_at_sgp4s_kilometre():
    # The ISS's TLE against SGP4 itself, with the real environment. SGP4's state at its epoch
    # carries its own short-period approximations: taken as it is, a velocity off by 0.05 m/s
    # (far inside them) already drifts 1 km an orbit along the track. So, as Orekit's TLE
    # converters do, the initial state is fitted to SGP4's positions over the first two orbits;
    # then the day is flown and compared. SGP4 itself is good to a few km a day in low orbit.
    # Drag from B*: B = Cd A/m = 2 B*/ρ0 (ρ0 = 0.15696615 kg m⁻² per Earth radius, Vallado §9.7);
    # the space weather of early June 2024 (F10.7 ~ 180, Ap ~ 10).
    from scipy.optimize import least_squares
    from sgp4.api import WGS72, Satrec

    sat = Satrec.twoline2rv(*ISS, WGS72)
    start = Scenario.from_dict({"duration_s": 60, "output_step_s": 60, "orbit": {"tle": ISS}})
    epoch, (r0, v0) = start.orbit.epoch, (start.compile()["r_eci"], start.compile()["v_eci"])
    env = {
        "gravity": {"field": "egm2008", "degree": 20, "order": 20},
        "third_bodies": ["sun", "moon"],
        "drag": {
            "atmosphere": "nrlmsise00",
            "space_weather": {"f107": 180, "f107a": 170, "ap": 10},
            "shape": {"cannonball": {"area_m2": 2 * 3.5104e-4 / 0.15696615, "cd": 1.0}},
        },
    }

    def fly(x, duration, step):
        sc = Scenario.from_dict(
            {
                "name": "iss",
                "duration_s": duration,
                "output_step_s": step,
                "spacecraft": {"mass_kg": 1.0},
                "orbit": {
                    "epoch": epoch.isoformat(),
                    "state": {"r_m": list(x[:3]), "v_m_s": list(x[3:])},
                },
                "model": {"attitude": "none"},
                "environment": env,
                "integrator": {"method": "dop853", "rtol": 1e-10},
            }
        )
        res = simulate(sc)
        return np.column_stack([res.columns[c] for c in ("x_m", "y_m", "z_m")])

    fit_span = 37 * 300.0  # two orbits
    ref_fit = _sgp4_gcrf(sat, epoch, np.arange(0.0, fit_span + 1, 300.0))
    x0 = np.array(list(r0) + list(v0))
    scale = np.array([1e3] * 3 + [1.0] * 3)
    fitted = least_squares(
        lambda d: (fly(x0 + d * scale, fit_span, 300.0) - ref_fit).ravel() / 1e3,
        np.zeros(6),
        diff_step=1e-3,
        x_scale=1.0,
    ).x
    x = x0 + fitted * scale
    assert np.linalg.norm(fitted[3:]) < 5.0  # the fit moved the velocity by less than 5 m/s
    ref_day = _sgp4_gcrf(sat, epoch, np.arange(0.0, 86400.0 + 1, 3600.0))
    err = np.linalg.norm(fly(x, 86400.0, 3600.0) - ref_day, axis=1)
    # Measured: 84 m at the epoch, 3.8 km after the day. SGP4's own error in low orbit grows by
    # 1 to 3 km a day, more under the ISS's drag, whose B* is itself a fit: 5 km is that level.
    assert err[0] < 500.0 and err.max() < 5e3, err.max()

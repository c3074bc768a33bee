"""Initial orbits: a TLE propagated by SGP4 to its epoch and turned into GCRF against sgp4's own
TEME output turned by the equinox-based route; Keplerian → state → Keplerian through scenarios;
geodetic outputs against ERFA (docs/models.md, "Initial orbit from a TLE", "Geodetic latitude,
longitude and height")."""

from __future__ import annotations

import math

import erfa
import numpy as np
import pytest
from sgp4.api import WGS72, Satrec

from impulso import Scenario, simulate
from impulso.environment import earth_orientation as eo
from impulso.native import core

ISS = [
    "1 25544U 98067A   24153.17509025  .00020162  00000+0  35104-3 0  9990",
    "2 25544  51.6393  34.6631 0005642 260.2910 238.1766 15.50732314456064",
]


def scenario(orbit: dict, **extra) -> Scenario:
    return Scenario.from_dict({"duration_s": 60, "output_step_s": 10, "orbit": orbit, **extra})


def test_iss_tle_at_its_epoch_is_sgp4s_teme_state_in_gcrf():
    s = scenario({"tle": ISS})
    assert s.orbit.epoch.isoformat().startswith("2024-06-01T04:12:07.797")
    p = s.compile()
    sat = Satrec.twoline2rv(*ISS, WGS72)
    code, r_km, v_km_s = sat.sgp4(sat.jdsatepoch, sat.jdsatepochF)
    assert code == 0
    # TEME → true of date by GMST82 − GAST, then the equinox-based NPB matrix (UT1 = UTC).
    tt1, tt2, ut11, ut12, _, _ = eo.erfa_instant(s.orbit.epoch, 0.0, None)
    angle = erfa.gmst82(ut11, ut12) - erfa.gst06a(ut11, ut12, tt1, tt2)
    c, sn = math.cos(angle), math.sin(angle)
    m = erfa.pnm06a(tt1, tt2).T @ np.array([[c, sn, 0], [-sn, c, 0], [0, 0, 1]])
    r = m @ (np.array(r_km) * 1e3)
    v = m @ (np.array(v_km_s) * 1e3)
    # The epoch is kept to the microsecond (the ISS moves 4 mm in half of one).
    assert np.linalg.norm(np.array(p["r_eci"]) - r) < 0.01
    assert np.linalg.norm(np.array(p["v_eci"]) - v) < 1e-5
    # TEME and GCRF differ by precession since 2000: 0.33° in 2024, 40 km at the ISS.
    assert 20e3 < np.linalg.norm(np.array(p["r_eci"]) - np.array(r_km) * 1e3) < 60e3


def test_tle_at_another_epoch_is_propagated_there():
    s = scenario({"tle": ISS, "epoch": "2024-06-01T06:00:00Z"})
    sat = Satrec.twoline2rv(*ISS, WGS72)
    jd, fr = 2460462.5, 0.25
    _, r_km, _ = sat.sgp4(jd, fr)
    assert np.linalg.norm(np.array(s.compile()["r_eci"])) == pytest.approx(
        np.linalg.norm(r_km) * 1e3, abs=1e-3
    )


@pytest.mark.parametrize(
    "e,i,raan,argp,nu",
    [
        (0.001, 51.6, 30.0, 80.0, 200.0),
        (0.3, 98.0, 270.0, 10.0, 45.0),
        (0.45, 5.0, 0.0, 300.0, 179.0),
    ],
)
def test_keplerian_state_keplerian_round_trip(e, i, raan, argp, nu):
    kep = {"a_km": 12000.0, "e": e, "i_deg": i, "raan_deg": raan, "argp_deg": argp, "nu_deg": nu}
    p = scenario({"keplerian": kep}).compile()
    q = scenario({"state": {"r_m": p["r_eci"], "v_m_s": p["v_eci"]}}).compile()
    assert q["r_eci"] == p["r_eci"] and q["v_eci"] == p["v_eci"]
    el = core().state_to_elements(3.986004418e14, q["r_eci"], q["v_eci"])
    assert el["a"] == pytest.approx(12000e3, rel=1e-12)
    assert el["e"] == pytest.approx(e, abs=1e-12)
    for got, want in ((el["i"], i), (el["raan"], raan), (el["argp"], argp), (el["nu"], nu)):
        assert math.remainder(math.degrees(got) - want, 360.0) == pytest.approx(0.0, abs=1e-8)


def test_geodetic_columns_match_erfa():
    s = scenario(
        {
            "keplerian": {
                "a_km": 6878.137,
                "e": 0.01,
                "i_deg": 97.4,
                "raan_deg": 10,
                "argp_deg": 0,
                "nu_deg": 80,
            }
        },
        duration_s=6000,
        output_step_s=600,
    )
    r = simulate(s)
    for k in range(0, len(r), 3):
        t = float(r["t_s"][k])
        r_itrf = eo.erfa_dcm_itrf_from_gcrf(s.orbit.epoch, t, None) @ np.array(
            [r["x_m"][k], r["y_m"][k], r["z_m"][k]]
        )
        lon, lat, h = erfa.gc2gd(1, r_itrf)
        assert r["lat_deg"][k] == pytest.approx(math.degrees(lat), abs=1e-9)
        assert r["lon_deg"][k] == pytest.approx(math.degrees(lon), abs=1e-9)
        assert r["height_m"][k] == pytest.approx(
            h, abs=1e-4
        )  # ERFA's gc2gd is good to 0.03 mm here
    # A near-polar orbit reaches high latitudes within the run.
    assert np.max(np.abs(r["lat_deg"])) > 75

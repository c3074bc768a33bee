"""impulso's orbit against brahe's (tests/data/reference/brahe/, README.md there): one day from the
same GCRF state at 2026-03-20T00:00:00 UTC, every 60 s row compared.

The cases use the real environment's fields (EGM2008 field, third bodies, drag, SRP), orbit
only. (The thesis's `{zonal: n}` terms are about the GCRF z axis, 0.14° from the pole of date in
2026: 5 km in the day on this orbit; docs/environment.md says so. They are not compared here.)

Error budget shared by every tolerance below (figures printed by make_reference.py):
- brahe's integration error: its DP5(4) at rtol 1e-13 against its RKF7(8) at rtol 1e-14 differ
  by 2.7 mm over the day (3 cm in the SRP case: the steps across the shadow edges); the J2 case
  against our own DOP853 (ERFA's pole of date) by 0.5 mm;
- impulso's: DOP853 at rtol 1e-13, below 0.1 mm (rtol 1e-12 and 1e-13 differ by 8e-5 m on J2);
- frames: both sides turn GCRF into ITRF by IAU 2006/2000A with UT1 = UTC and no polar motion or
  pole offsets (the references were made with brahe's all-zero EOP); two implementations of it
  agree to microarcseconds, sub-millimetre here.
So 0.1 m is the floor: 30 times that budget, and 10 times below what a wrong constant does (the
GM of EGM96 instead of EGM2008's moves the J2 orbit 1.0 m, its J2 0.4 m, a J2 about the GCRF
pole instead of the pole of date 5 km).
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import numpy as np

from impulso import Scenario, simulate

REFERENCE = Path(__file__).resolve().parents[1] / "data" / "reference" / "brahe"
COLUMNS = ("t_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s")
EPOCH = "2026-03-20T00:00:00Z"
MASS_KG = 4.0
DRAG_SHAPE = {"cannonball": {"area_m2": 0.03, "cd": 2.2}}
SRP_SHAPE = {"cannonball": {"area_m2": 0.03, "cr": 1.5}}
EGM2008_20 = {"field": "egm2008", "degree": 20, "order": 20}
FLOOR_M = 0.1

# What each case adds to the scenario's environment (the contract's field names).
ENVIRONMENT = {
    "j2": {"gravity": {"field": "egm2008", "degree": 2, "order": 0}},
    "egm2008_20": {"gravity": EGM2008_20},
    "egm2008_20_sun_moon": {"gravity": EGM2008_20, "third_bodies": ["sun", "moon"]},
    "harris_priester": {
        "gravity": EGM2008_20,
        "drag": {"atmosphere": "harris_priester", "shape": DRAG_SHAPE, "harris_priester_n": 6},
    },
    "srp": {"gravity": EGM2008_20, "srp": {"shape": SRP_SHAPE, "shadow": "conical"}},
    # The contract names no space-weather fields yet; these are the ones the reference needs
    # (brahe's constant inputs: F10.7 of the previous day, its 81-day mean, the daily Ap).
    "nrlmsise00": {
        "gravity": EGM2008_20,
        "drag": {
            "atmosphere": "nrlmsise00",
            "shape": DRAG_SHAPE,
            "space_weather": {"f107": 150, "f107a": 150, "ap": 15},
        },
    },
}


@cache
def reference(name: str) -> tuple[list[float], list[float], np.ndarray]:
    """The case's initial GCRF state at full precision (from its header) and its rows."""
    r_m = v_m_s = None
    rows = []
    for line in (REFERENCE / f"{name}.csv").read_text().splitlines():
        if line.startswith("#"):
            if "r_m = [" in line:
                r_m = ast.literal_eval(line.split("=", 1)[1].strip())
            elif "v_m_s = [" in line:
                v_m_s = ast.literal_eval(line.split("=", 1)[1].strip())
        elif line[0].isdigit():
            rows.append([float(v) for v in line.split(",")])
        else:
            assert line == ",".join(COLUMNS), line
    assert r_m is not None and v_m_s is not None, f"{name}.csv: no initial state in the header"
    table = np.array(rows)
    # The first row is the header's state to the CSV's micrometre rounding.
    assert np.allclose(table[0, 1:4], r_m, atol=1e-6) and np.allclose(
        table[0, 4:], v_m_s, atol=1e-9
    )
    return r_m, v_m_s, table


def scenario(name: str, environment: dict | None = None, model: dict | None = None) -> Scenario:
    """One day of case `name` from its reference's initial state, orbit only, output every 60 s."""
    r_m, v_m_s, _ = reference(name)
    return Scenario.from_dict(
        {
            "name": f"brahe-{name}",
            "duration_s": 86400,
            "output_step_s": 60,
            "spacecraft": {"mass_kg": MASS_KG},
            "orbit": {"epoch": EPOCH, "state": {"r_m": r_m, "v_m_s": v_m_s}},
            # No EOP file: UT1 = UTC, xp = yp = 0, the references' Earth orientation.
            "environment": {
                "gravity_gradient": False,
                **(ENVIRONMENT[name] if environment is None else environment),
            },
            "model": {"attitude": "none"} if model is None else model,
            # Tight enough that impulso's own error is far below the floor (module docstring).
            "integrator": {"method": "dop853", "rtol": 1e-13},
        }
    )


def position_error(name: str, s: Scenario) -> tuple[np.ndarray, np.ndarray]:
    """|r_impulso − r_brahe| at every reference row, and the reference rows."""
    _, _, ref = reference(name)
    result = simulate(s)
    got = np.column_stack([np.asarray(result[c], float) for c in COLUMNS])
    assert got.shape == ref.shape, (got.shape, ref.shape)
    assert np.array_equal(got[:, 0], ref[:, 0])
    return np.linalg.norm(got[:, 1:4] - ref[:, 1:4], axis=1), ref


def effect(name: str, without: str) -> np.ndarray:
    """How far a force moves the reference orbit: |r(name) − r(without)| at every row."""
    return np.linalg.norm(reference(name)[2][:, 1:4] - reference(without)[2][:, 1:4], axis=1)


def assert_within(err: np.ndarray, tol: np.ndarray | float, name: str) -> None:
    worst = int(np.argmax(err - tol))
    assert np.all(err <= tol), (
        f"{name}: {err[worst]:.3f} m from brahe at t = {60 * worst} s (tolerance {np.broadcast_to(tol, err.shape)[worst]:.3f} m)"
    )


def test_j2_from_egm2008_c20():
    # Same GM, R and C20 as brahe (EGM2008's), J2 about the pole of date: only the budget remains.
    err, _ = position_error("j2", scenario("j2"))
    assert_within(err, FLOOR_M, "j2")


def test_egm2008_degree_and_order_20():
    # The same field on both sides, evaluated in ITRF: again only the budget. A missing or
    # misnormalised tesseral term costs metres to hundreds of metres (the whole 20x20 field less
    # J2 moves this orbit 1.75 km in the day).
    err, _ = position_error("egm2008_20", scenario("egm2008_20"))
    assert_within(err, FLOOR_M, "egm2008_20")


def test_egm2008_20_with_sun_and_moon():
    # brahe used its analytic low-precision Sun and Moon (Montenbruck & Gill 3.3.2: 4.7′ and 1.1′,
    # 290 km, from ERFA's epv00 and moon98 at the epoch); flying the orbit with ERFA's bodies instead
    # moves it 0.26 m in the day (make_reference.py). impulso may use either, so the tolerance is
    # the floor plus three times that; leaving out the Moon or the Sun (together 190 m) still fails.
    err, _ = position_error("egm2008_20_sun_moon", scenario("egm2008_20_sun_moon"))
    assert_within(err, FLOOR_M + 3 * 0.26, "egm2008_20_sun_moon")


def test_harris_priester_drag():
    # The drag moves the orbit 3.9 km in the day. Montenbruck & Gill's density is
    # ρm + (ρM − ρm) cos^n(ψ/2), evaluated as ((1 + cos ψ)/2)^(n/2); brahe raises (1 + cos ψ)/2 to
    # its "n = 3" itself, i.e. cos^6(ψ/2): the book's n = 6, which is what impulso is given here.
    # Both take the height and the bulge from the GCRF position (the book means true of date,
    # 0.14° apart in 2026): what remains is the Sun (brahe's series 5′ from ours), a few metres
    # of height and the co-rotation's details, 0.02 % of the effect measured. 1 % covers that
    # fifty times; a fault does not fit in it (the book's n = 3 instead of 6 is 20 % off, an
    # atmosphere that does not co-rotate changes the drag by up to 8 %).
    err, _ = position_error("harris_priester", scenario("harris_priester"))
    assert_within(err, FLOOR_M + 0.01 * effect("harris_priester", "egm2008_20"), "harris_priester")


def test_solar_radiation_pressure_with_conical_shadow():
    # SRP moves the orbit 16 m in the day. brahe: P0 = 4.56e-6 N/m² at 1 AU scaled by (AU/d)²,
    # as impulso. Its Sun is Montenbruck & Gill's series without the perihelion's drift in the
    # J2000 frame (0.3225°/century, 5′ in 2026; ours is 0.6′ from ERFA's, brahe's 4.7′): that moves
    # each shadow edge by 1.3 s, and swapping our series for brahe's moves impulso's orbit by
    # up to 0.52 m (measured; impulso then agrees with brahe to 0.29 m). So the tolerance is the
    # floor, 2 % of the effect and 0.8 m for the Sun; no shadow at all (8.1 m off) does not fit. A
    # cylindrical shadow does (0.07 m from the conical one): this case does not tell the penumbra
    # apart (tests/validation/test_environment.py does).
    err, _ = position_error("srp", scenario("srp"))
    assert_within(err, FLOOR_M + 0.8 + 0.02 * effect("srp", "egm2008_20"), "srp")


def test_nrlmsise00_drag():
    # The drag moves the orbit 4.5 km in the day. NRLMSISE-00 ports agree to round-off given the
    # same inputs: brahe's are constant (F10.7 = F10.7a = 150, daily Ap = 15, switch 9 = 1), the
    # geodetic position from ITRF, local solar time = UT/3600 + lon/15. What remains is the
    # co-rotation and the geodetic conversion (WGS84 on both sides): 1% of the effect, as for
    # Harris-Priester, with a density fault (a 3-hour ap history, F10.7 of the day) well outside.
    err, _ = position_error("nrlmsise00", scenario("nrlmsise00"))
    assert_within(err, FLOOR_M + 0.01 * effect("nrlmsise00", "egm2008_20"), "nrlmsise00")

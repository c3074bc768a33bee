"""The bounds a scenario's numbers must keep, each with its physical reason (docs/scenario.md).

A number outside these is almost surely a typo or a unit slip, and some (1e308, 1e-300) would
overflow or underflow in the compiled problem or in the core. Every bound is wide enough for
any small satellite and most large spacecraft; the derived checks (acceleration, spin, cost)
live in `models.py` and `cost.py`.
"""

from __future__ import annotations

from datetime import datetime, timezone

# ---------------------------------------------------------------- time

MAX_DURATION_S = 30 * 86400.0  # a month: a laptop run, not a mission
MIN_DURATION_S = 1e-3  # shorter than any attitude motion a thruster makes visible
MIN_TIME_STEP_S = 1e-6  # the core's firing resolution (edges at 1 ns, pulses of 1 µs)
MIN_FIRING_S = 1e-6
# A valve ramp is 0 or at least 16 ε × max(duration_s, 1 s) (ε = 2.2e-16, the machine epsilon):
# at a time t the core merges stretches shorter than 8 ε t away (t + δ does not resolve δ), so a
# shorter ramp is a number the run cannot follow (1e-15 s is a unit slip, not a valve).
RAMP_RESOLUTION = 16.0 * 2.0**-52


def shortest_ramp_s(duration_s: float) -> float:
    """The shortest valve ramp a run of `duration_s` resolves, s (the core's `shortest_ramp`)."""
    return RAMP_RESOLUTION * max(abs(duration_s), 1.0)


MAX_FIRINGS = 10_000
# A scenario or dispersions file: read to this many bytes at most (10,000 firings take 0.7 MB).
MAX_SCENARIO_BYTES = 16 * 1024 * 1024
# The core stops a run that takes more steps than this (its backstop, `max_steps` in the
# compiled problem), naming the time: about a minute of one core at the cost of a step.
CORE_MAX_STEPS = 50_000_000
# The epoch: a century before the first satellite to two after today. UTC conversion of any
# offset inside this range cannot overflow `datetime`.
MIN_EPOCH = datetime(1900, 1, 1, tzinfo=timezone.utc)
MAX_EPOCH = datetime(2200, 1, 1, tzinfo=timezone.utc)

# ---------------------------------------------------------------- vehicle

MIN_MASS_KG, MAX_MASS_KG = 1e-3, 1e5  # a 1 g chip-sat .. a 100 t station module
MIN_SIZE_M, MAX_SIZE_M = 1e-3, 100.0  # 1 mm .. the ISS's 109 m truss, rounded down
# Principal moments: the box of the extreme masses and sizes above spans 1.7e-10 .. 1.7e8 kg·m².
MIN_MOMENT_KGM2, MAX_MOMENT_KGM2 = 1e-10, 1e9
# Largest/smallest principal moment. The core inverts the tensor in double precision: at 1e12
# its inverse keeps only about 4 significant digits (16 − 12). The thinnest box allowed
# (1 mm × 1 mm × 100 m) has 5e9.
MAX_INERTIA_CONDITION = 1e12
MAX_POSITION_M = 100.0  # a nozzle at most a vehicle's largest size from the centre of mass

# ---------------------------------------------------------------- thrusters

MIN_THRUST_N, MAX_THRUST_N = (
    1e-9,
    1e6,
)  # below the weakest electric thruster (0.1 µN) .. an upper stage's engine
MIN_ISP_S, MAX_ISP_S = 1.0, 1e5  # below any cold gas (≈ 30 s) .. above any ion engine (≈ 1e4 s)
# What the thrusters on at once may give the (lightest) vehicle: about 10 g, beyond any
# spacecraft's propulsion and far beyond what the step control of an orbit needs to follow.
MAX_THRUST_ACCEL_M_S2 = 100.0
# Δv the firings may give (∫ F/m dt): ten times the most any spacecraft has made (Dawn, 11 km/s),
# and v/c below 4e-4, so that Newtonian mechanics holds to 1e-7.
MAX_DELTA_V_M_S = 1e5
MAX_THRUSTERS = 64  # `thrusters_on` is a 64-bit mask

# ---------------------------------------------------------------- orbit and attitude

# The Earth's Hill sphere (≈ 1.5 million km): beyond it the Sun, not the Earth, holds the
# vehicle, and an Earth-centred model means nothing. Four times the Moon's distance.
MAX_RADIUS_M = 1.5e9
MAX_RADIUS_KM = MAX_RADIUS_M / 1e3
MAX_ALTITUDE_KM = 1.49e6  # a round figure whose radius R_E + altitude stays inside MAX_RADIUS_M
# Initial speed at most this many times the local escape speed sqrt(2 mu / r): hyperbolic
# excess up to sqrt(8) times it, more than any launch has given (New Horizons: 16.3 km/s in LEO,
# 1.5 times escape).
MAX_SPEED_PER_ESCAPE = 3.0
MAX_RATE_RAD_S = 10.0  # per axis; 95 rpm, beyond any spacecraft's tumble

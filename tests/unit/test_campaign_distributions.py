"""The draws follow their distributions: moments against the closed forms, with tolerances of
4 standard errors for the sample count (a false failure about once in 16,000 runs per check;
the seed is fixed, so a run that passes always passes)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from impulso import presets
from impulso.campaign import build_plan
from impulso.campaign.dispersions import dispersions_from_data

N = 4000
Z = 4.0


def draws(vary: dict, column: str | list[str], n: int = N, scenario=None) -> np.ndarray:
    plan = build_plan(
        scenario or presets.get("thesis"),
        dispersions_from_data({"vary": vary, "seed": 2026}),
        samples=n,
    )
    cols = [column] if isinstance(column, str) else column
    rows = [plan.realise(k)[0] for k in range(n)]
    return np.array([[r[c] for c in cols] for r in rows]).squeeze()


def check_mean_std(x: np.ndarray, mean: float, std: float) -> None:
    n = len(x)
    assert abs(x.mean() - mean) < Z * std / math.sqrt(n), (x.mean(), mean)
    # The sample standard deviation's standard error, σ/√(2(n−1)), for a normal or near-normal draw.
    assert abs(x.std(ddof=1) - std) < Z * std / math.sqrt(2 * (n - 1)) * 1.5, (x.std(ddof=1), std)


def test_normal_sigma_pct_is_relative_to_the_base_value():
    x = draws({"spacecraft.mass_kg": {"normal": {"sigma_pct": 2}}}, "spacecraft.mass_kg")
    check_mean_std(x, 5.0, 0.1)


def test_normal_with_a_mean_and_sigma():
    x = draws(
        {"attitude.rate_rad_s[1]": {"normal": {"mean": 0.01, "sigma": 0.002}}},
        "attitude.rate_rad_s[1]",
    )
    check_mean_std(x, 0.01, 0.002)


def test_truncated_normal_stays_in_its_window_with_the_truncated_mean():
    low, high, mu, sigma = 4.9, 5.3, 5.0, 0.2
    x = draws(
        {"spacecraft.mass_kg": {"normal": {"sigma": sigma, "truncate": [low, high]}}},
        "spacecraft.mass_kg",
    )
    assert x.min() >= low and x.max() <= high
    a, b = (low - mu) / sigma, (high - mu) / sigma
    phi = lambda z: math.exp(-z * z / 2) / math.sqrt(2 * math.pi)  # noqa: E731
    cdf = lambda z: 0.5 * math.erfc(-z / math.sqrt(2))  # noqa: E731
    mass = cdf(b) - cdf(a)
    mean = mu + sigma * (phi(a) - phi(b)) / mass
    var = sigma**2 * (1 + (a * phi(a) - b * phi(b)) / mass - ((phi(a) - phi(b)) / mass) ** 2)
    assert abs(x.mean() - mean) < Z * math.sqrt(var / N)
    assert abs(x.std(ddof=1) - math.sqrt(var)) < 0.05 * math.sqrt(var)


def test_uniform_between_its_bounds():
    x = draws({"spacecraft.mass_kg": {"uniform": {"low": 4.8, "high": 5.2}}}, "spacecraft.mass_kg")
    assert x.min() >= 4.8 and x.max() <= 5.2
    check_mean_std(x, 5.0, 0.4 / math.sqrt(12))
    # Uniform: each tenth of the interval holds a tenth of the draws (binomial error).
    counts = np.histogram(x, bins=10, range=(4.8, 5.2))[0]
    assert np.all(np.abs(counts - N / 10) < Z * math.sqrt(N * 0.1 * 0.9))


def test_the_misalignment_cone_is_uniform_over_its_cap():
    h = 2.0
    x = draws(
        {"thrusters.misalignment_deg[1]": {"cone": {"half_angle_deg": h}}},
        ["thrusters.misalignment_deg[1]", "thrusters.azimuth_deg[1]"],
    )
    angle, azimuth = x[:, 0], x[:, 1]
    assert angle.max() <= h
    # Uniform over the cap: cos(angle) uniform on [cos h, 1].
    c = np.cos(np.radians(angle))
    lo = math.cos(math.radians(h))
    check_mean_std(c, (1 + lo) / 2, (1 - lo) / math.sqrt(12))
    check_mean_std(azimuth, 180.0, 360.0 / math.sqrt(12))


def test_a_normal_misalignment_is_rayleigh_in_angle():
    sigma = 0.5
    x = draws(
        {"thrusters.misalignment_deg": {"normal": {"sigma": sigma}}},
        "thrusters.misalignment_deg[3]",
    )
    # Two normal tilt components of sigma: the angle is Rayleigh(sigma).
    mean, std = sigma * math.sqrt(math.pi / 2), sigma * math.sqrt((4 - math.pi) / 2)
    assert abs(x.mean() - mean) < Z * std / math.sqrt(N)
    assert abs(x.std(ddof=1) - std) < 0.05 * std


def test_timing_jitter_is_normal_about_the_scheduled_time():
    x = draws({"firings[0].start_s": {"jitter": {"sigma_s": 0.002}}}, "firings[0].start_s")
    check_mean_std(x, 5.0, 0.002)


def test_each_thrusters_thrust_is_drawn_on_its_own():
    x = draws(
        {"thrusters.thrust_N": {"normal": {"sigma_pct": 5}}},
        [f"thrusters.thrust_N[{k}]" for k in range(1, 9)],
        n=2000,
    )
    for k in range(8):
        check_mean_std(x[:, k], 1.0, 0.05)
    # Independent thrusters: correlations within 4/√n of 0.
    corr = np.corrcoef(x.T)
    assert np.all(np.abs(corr[np.triu_indices(8, 1)]) < Z / math.sqrt(2000))


@pytest.mark.parametrize("column", ["attitude.rate_rad_s[0]", "attitude.rate_rad_s[2]"])
def test_a_vector_path_draws_each_component(column):
    x = draws({"attitude.rate_rad_s": {"normal": {"sigma": 0.001}}}, column, n=2000)
    check_mean_std(x, 0.0, 0.001)

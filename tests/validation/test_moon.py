"""The core's analytic Moon (crates/impulso-core/src/environment/moon.rs, Montenbruck & Gill's
low-precision series) against ERFA's moon98 (Meeus's abridged ELP2000-82B, a few arcseconds,
GCRS) over a century, 1950 to 2050, every 1.3 days (28 000 dates, every phase and node).

Measured: the direction within 5.5 arcminutes (rms 1.3′), the distance within 500 km (rms 160 km),
as Montenbruck & Gill §3.3.2 say of the series ("a few arcminutes", "about 500 km"): what it
leaves out are terms of up to 40″ in longitude and of tens of km in distance, which add up at
some dates."""

import numpy as np
import pytest

erfa = pytest.importorskip("erfa")

AU = 1.495978707e11
# What we measure, with a margin of a tenth: a change in the series' coefficients shows.
MAX_ARCMIN = 6.0
MAX_DISTANCE_M = 550e3


def test_the_analytic_moon_is_within_arcminutes_of_erfa():
    from impulso.native import core

    jds = np.arange(2433282.5, 2469807.5, 1.3)
    angles, distances = [], []
    for jd in jds:
        pv = erfa.moon98(jd, 0.0)
        ref = np.asarray(pv["p"], float) * AU
        ours = np.asarray(core().moon_gcrf((jd - 2451545.0) / 36525.0))
        cos = np.clip(np.dot(ours, ref) / (np.linalg.norm(ours) * np.linalg.norm(ref)), -1.0, 1.0)
        angles.append(np.degrees(np.arccos(cos)) * 60.0)
        distances.append(abs(np.linalg.norm(ours) - np.linalg.norm(ref)))
    worst_arcmin, worst_distance = max(angles), max(distances)
    print(
        f"moon: worst {worst_arcmin:.2f}′ (rms {np.sqrt(np.mean(np.square(angles))):.2f}′), "
        f"distance {worst_distance / 1e3:.0f} km (rms {np.sqrt(np.mean(np.square(distances))) / 1e3:.0f} km)"
    )
    assert worst_arcmin < MAX_ARCMIN, worst_arcmin
    assert worst_distance < MAX_DISTANCE_M, worst_distance
    # and it is not better by luck than the series can be: the rms is arcminutes, not seconds
    assert np.sqrt(np.mean(np.square(angles))) > 0.3

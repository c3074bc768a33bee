"""The core's analytic Sun (crates/impulso-core/src/environment/sun.rs) against ERFA's epv00 (the
Earth's heliocentric position, VSOP87-based, to kilometres): the direction to within 0.6
arcminute and the distance to 1e-4 over a century, 1950 to 2050, every 12 days."""

import numpy as np
import pytest

erfa = pytest.importorskip("erfa")


def test_the_analytic_sun_is_within_an_arcminute_of_erfa():
    from impulso.native import core

    worst_arcmin, worst_distance = 0.0, 0.0
    for jd in np.arange(2433282.5, 2469807.5, 12.0):
        heliocentric, _ = erfa.epv00(jd, 0.0)
        sun = -np.asarray(heliocentric["p"], float) * 1.495978707e11  # au -> m
        u, r = core().sun_gcrf((jd - 2451545.0) / 36525.0)
        cos = np.clip(np.dot(u, sun) / np.linalg.norm(sun), -1.0, 1.0)
        worst_arcmin = max(worst_arcmin, np.degrees(np.arccos(cos)) * 60.0)
        worst_distance = max(worst_distance, abs(r / np.linalg.norm(sun) - 1.0))
    assert worst_arcmin < 0.7, worst_arcmin
    assert worst_distance < 1e-4, worst_distance

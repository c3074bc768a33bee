"""The core's IGRF-14 (crates/impulso-core/src/environment/magnetic.rs, Cartesian recursions in
Earth-fixed axes) against ppigrf (an independent pure-Python IGRF of the same IAGA coefficient
file, summing Schmidt functions in spherical components): B at 1 200 points from the surface to
geostationary radius, at all latitudes short of the poles (where ppigrf's B_phi divides by
sin(colatitude)), over 1900-2030."""

import datetime as dt

import numpy as np
import pytest

ppigrf = pytest.importorskip("ppigrf")


def _decimal_year(date: dt.datetime) -> float:
    """The core's decimal year whose linear interpolation between IGRF's 5-year epochs (1 January)
    is ppigrf's, which is linear in time between the same dates."""
    first = (date.year // 5) * 5
    a, b = dt.datetime(first, 1, 1), dt.datetime(first + 5, 1, 1)
    return first + 5.0 * (date - a).total_seconds() / (b - a).total_seconds()


def _spherical(b_itrf: np.ndarray, colat: np.ndarray, lon: np.ndarray) -> np.ndarray:
    t, p = np.radians(colat), np.radians(lon)
    r_hat = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1)
    t_hat = np.stack([np.cos(t) * np.cos(p), np.cos(t) * np.sin(p), -np.sin(t)], -1)
    p_hat = np.stack([-np.sin(p), np.cos(p), np.zeros_like(p)], -1)
    return np.stack([(b_itrf * e).sum(-1) for e in (r_hat, t_hat, p_hat)], -1)


@pytest.mark.parametrize(
    "date",
    [
        dt.datetime(1900, 1, 1),
        dt.datetime(1963, 7, 14, 6),
        dt.datetime(2000, 1, 1),
        dt.datetime(2012, 2, 29, 12),
        dt.datetime(2020, 1, 1),
        dt.datetime(2024, 10, 3),
        dt.datetime(2026, 3, 1),
        dt.datetime(2029, 12, 31),
    ],
)
def test_b_matches_ppigrf(date):
    from impulso.native import core

    rng = np.random.default_rng(date.toordinal())
    n = 150
    colat = rng.uniform(0.5, 179.5, n)
    lon = rng.uniform(-180.0, 180.0, n)
    r_km = np.concatenate(
        [np.full(20, 6371.2), rng.uniform(6371.2, 8371.2, n - 30), np.full(10, 42164.0)]
    )
    t, p = np.radians(colat), np.radians(lon)
    r_itrf = (r_km * 1e3)[:, None] * np.stack(
        [np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1
    )
    ours = _spherical(
        np.asarray(core().igrf_b_itrf(_decimal_year(date), r_itrf.tolist())) * 1e9, colat, lon
    )
    br, bt, bp = ppigrf.igrf_gc(r_km, colat, lon, date)
    theirs = np.stack([br[0], bt[0], bp[0]], -1)
    # Both sum the same ~200 terms in double precision, none much above |B|: they agree to ~2e-15
    # of |B| (1e-10 nT); 1e-13 leaves room for other libms' trigonometry and still fails for any
    # coefficient off by 1e-8 nT, or a date mapped to the wrong day (~0.05 nT).
    err = np.linalg.norm(ours - theirs, axis=-1) / np.linalg.norm(theirs, axis=-1)
    assert err.max() < 1e-13, (err.max(), np.argmax(err))


def test_years_outside_the_model_name_the_epoch():
    from impulso.native import core

    with pytest.raises(Exception) as e:
        core().igrf_b_itrf(2030.5, [[7e6, 0.0, 0.0]])
    assert getattr(e.value, "field", None) == "orbit.epoch"

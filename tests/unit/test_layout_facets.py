"""layout.png's polygons are the zonotope's facets: by the divergence theorem their areas and
supports give its volume, V = Σ h·A / 3, which must equal Shephard's sum of determinants, and
the area-weighted normals of a closed surface sum to zero."""

from __future__ import annotations

import numpy as np
import pytest

from impulso.analysis.layout_plot import facets
from impulso.engine import layout as lay


def _area_normal(poly: np.ndarray) -> np.ndarray:
    """½ Σ p_i × p_{i+1}: the vector area of a planar polygon with its corners in order."""
    return 0.5 * np.cross(poly, np.roll(poly, -1, axis=0)).sum(axis=0)


@pytest.mark.parametrize("seed", range(20))
def test_the_facets_close_and_hold_the_zonotopes_volume(seed):
    rng = np.random.default_rng(seed)
    g = rng.normal(size=(3, int(rng.integers(3, 10))))
    polys = facets(lay.vertices(g), g)
    assert len(polys) == 2 * len(lay.plane_normals(g))
    centre = g.sum(axis=1) / 2  # the image of the cube's centre
    total, volume = np.zeros(3), 0.0
    for p in polys:
        p = p - centre
        a = _area_normal(p)
        # corners in order about the normal: the vector area points away from the centre
        a = a if a @ p.mean(axis=0) > 0 else -a
        total += a
        volume += (p[0] @ a) / 3.0
    scale = np.abs(g).max()
    assert np.abs(total).max() < 1e-12 * scale**2
    assert volume == pytest.approx(lay.volume(g), rel=1e-12)

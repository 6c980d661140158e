"""Grassland layer (paper section 3): projection intensity and ground colour raster."""

from __future__ import annotations

import numpy as np
import pytest

from farm_pipeline.environment import ground as G
from farm_pipeline.core.errors import ConfigError, InputError


def scene(seed=0):
    rs = np.random.default_rng(seed)
    rgb = np.clip(rs.normal(110, 20, (64, 64, 3)), 0, 255).astype(np.uint8)
    cls = np.zeros((64, 64), np.uint8)
    cls[:, 32:] = 1  # fields on the right
    cls[:16, :16] = 2  # trees top-left
    return rgb, cls


def test_zero_intensity_gives_base_colours():
    rgb, cls = scene()
    p = G.GrassParams(projection_intensity=0.0, field_intensity=0.0, tree_intensity=0.0,
                      grass_colour=(96.0, 118.0, 68.0))
    g = G.ground_colour(rgb, cls, 1.0, p)
    assert g.dtype == np.uint8 and g.shape == rgb.shape
    np.testing.assert_array_equal(g[cls == 0], np.rint(np.broadcast_to(p.grass_colour, ((cls == 0).sum(), 3))))
    np.testing.assert_array_equal(np.unique(g[cls == 1], axis=0), [np.rint(p.soil_colour)])
    np.testing.assert_array_equal(np.unique(g[cls == 2], axis=0), [np.rint(p.forest_floor_colour)])


def test_full_intensity_without_base_reproduces_satellite():
    rgb, cls = scene(1)
    p = G.GrassParams(projection_intensity=1.0, grass_colour=None, blur_m=0.0)
    g = G.ground_colour(rgb, cls, 1.0, p)
    m = cls == 0
    assert np.abs(g[m].astype(int) - rgb[m].astype(int)).max() <= 1


@pytest.mark.parametrize("k", [0.25, 0.5, 0.8])
def test_intensity_scales_the_satellite_offsets(k):
    rgb, cls = scene(2)
    p = G.GrassParams(projection_intensity=k, blur_m=0.0, grass_colour=(96.0, 118.0, 68.0))
    g = G.ground_colour(rgb, cls, 1.0, p).astype(float)
    m = cls == 0
    src = rgb[m].astype(float)
    np.testing.assert_allclose(g[m].mean(0), p.grass_colour, atol=1.0)
    np.testing.assert_allclose(g[m].std(0), k * src.std(0), rtol=0.05, atol=0.6)
    # offsets are correlated with the satellite colour, pixel by pixel
    assert np.corrcoef(g[m][:, 1], src[:, 1])[0, 1] > 0.99


def test_roads_masks_and_grass_mask():
    rgb, cls = scene(3)
    roads = np.zeros(cls.shape, bool)
    roads[30:34, :] = True
    g = G.ground_colour(rgb, cls, 1.0, G.GrassParams(), road_mask=roads)
    np.testing.assert_array_equal(np.unique(g[roads], axis=0), [np.rint(G.GrassParams().road_colour)])
    gm = G.grass_mask(cls, roads)
    assert not (gm & roads).any() and gm.sum() == ((cls == 0) & ~roads).sum()


def test_no_background_is_fine():
    rgb, _ = scene()
    g = G.ground_colour(rgb, np.ones((64, 64), np.uint8), 1.0)
    assert g.shape == (64, 64, 3)


def test_bad_inputs():
    rgb, cls = scene()
    with pytest.raises(InputError, match="unknown class"):  # 3 is water, 4 built-up (issue 21), 5 is nothing
        G.ground_colour(rgb, np.full((64, 64), 5, np.uint8), 1.0)
    with pytest.raises(InputError, match="shape"):
        G.ground_colour(rgb, cls[:10], 1.0)
    with pytest.raises(InputError, match="uint8"):
        G.ground_colour(rgb.astype(float), cls, 1.0)
    with pytest.raises(ConfigError):
        G.ground_colour(rgb, cls, 1.0, G.GrassParams(projection_intensity=1.5))
    with pytest.raises(ConfigError):
        G.ground_colour(rgb, cls, 1.0, G.GrassParams(soil_colour=(300, 0, 0)))


def test_default_grass_base_is_the_tiles_mean_grass_colour():
    """GrassParams() (grass_colour None): the base is the mean satellite colour of the grass pixels,
    so with k = 0 the grass is one colour equal to that mean, and k scales the offsets around it."""
    rgb, cls = scene(3)
    m = cls == 0
    for k in (0.0, 0.6):
        g = G.ground_colour(rgb, cls, 1.0, G.GrassParams(projection_intensity=k, blur_m=0.0)).astype(float)
        np.testing.assert_allclose(g[m].mean(0), rgb[m].astype(float).mean(0), atol=1.0)
        np.testing.assert_allclose(g[m].std(0), k * rgb[m].astype(float).std(0), rtol=0.05, atol=0.6)

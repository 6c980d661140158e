"""The grass colour is the same in every tile that sees a pixel (issue 16, point 6)."""

import numpy as np
import pytest

from farm_pipeline.environment import ground as grass
from farm_pipeline.environment import ground_region


def _two_tiles():
    """Two overlapping windows of one image whose grass means differ (a dark field in one)."""
    rng = np.random.default_rng(0)
    img = np.clip(rng.normal((100, 120, 70), 12, (64, 160, 3)), 0, 255).astype(np.uint8)
    img[:, :40] = np.clip(img[:, :40].astype(int) - 40, 0, 255).astype(np.uint8)  # darker grass far west
    cls = np.zeros((64, 160), np.uint8)
    return img, cls


def test_region_reference_makes_the_overlap_identical():
    img, cls = _two_tiles()
    a, b = (slice(None), slice(0, 100)), (slice(None), slice(60, 160))  # overlap: columns 60..100
    p = grass.GrassParams(projection_intensity=0.6, blur_m=0.0)
    tile_a = grass.ground_colour(img[a], cls[a], 1.0, p).astype(int)
    tile_b = grass.ground_colour(img[b], cls[b], 1.0, p).astype(int)
    step_tile = np.abs(tile_a[:, 60:] - tile_b[:, :40]).mean()
    ref = (100.0, 120.0, 70.0)
    ra = grass.ground_colour(img[a], cls[a], 1.0, p, grass_reference=ref)
    rb = grass.ground_colour(img[b], cls[b], 1.0, p, grass_reference=ref)
    assert step_tile > 3.0  # the tile mean steps: (1 - k) * (mean_a - mean_b)
    assert np.array_equal(ra[:, 60:], rb[:, :40])
    # k = 0 with the reference: the region's colour everywhere
    flat = grass.ground_colour(img[a], cls[a], 1.0, grass.GrassParams(projection_intensity=0.0), grass_reference=ref)
    assert (flat == np.rint(ref).astype(np.uint8)).all()


def test_region_grass_colour_is_bounded_and_the_same_for_every_tile(tmp_path):
    from farm_pipeline.synth.farm import write_synthetic_region
    from resources import RegionCatalog

    write_synthetic_region(tmp_path, name="gr", seed=3, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    cat = RegionCatalog(region_configs=[str(tmp_path / "region.yaml")])
    cfg = cat.region("gr")
    _, grid = cat.grid("gr")
    c = ground_region.region_grass_colour(cfg, grid)
    assert len(c) == 3 and all(0 <= v <= 255 for v in c)
    g = c[1]
    assert g >= c[0]  # vegetated pixels: green over red
    assert ground_region.region_grass_colour(cfg, grid) == c  # deterministic
    # the windowed path (large rasters) gives a colour from the same sample grid
    small = ground_region._WHOLE_PX
    try:
        ground_region._WHOLE_PX = 0
        c2 = ground_region.region_grass_colour(cfg, grid)
    finally:
        ground_region._WHOLE_PX = small
    assert c2 == pytest.approx(c, abs=0.6)

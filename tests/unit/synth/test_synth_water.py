"""Synthetic farms with water (generate_farm(water=True)): truth consistency, determinism, and
dry scenes unchanged."""

import hashlib

import numpy as np
import pytest
import rasterio.features

from farm_pipeline.environment.water import shore_level
from farm_pipeline.synth.farm import CLASS_FIELD, CLASS_TREE, CLASS_WATER, generate_farm


def _digest(s):
    return hashlib.sha256(s.rgb.tobytes() + s.nir.tobytes() + s.dem.tobytes() + s.class_map.tobytes()).hexdigest()


@pytest.fixture(scope="module")
def wet():
    return generate_farm(seed=1, size_m=512, pixel_size=0.5, water=True)


def test_dry_default_unchanged_and_water_deterministic():
    a = generate_farm(seed=2, size_m=192, pixel_size=1.0)
    b = generate_farm(seed=2, size_m=192, pixel_size=1.0, water=False)
    assert _digest(a) == _digest(b) and a.water is None and not (a.class_map == CLASS_WATER).any()
    c = generate_farm(seed=2, size_m=192, pixel_size=1.0, water=True)
    d = generate_farm(seed=2, size_m=192, pixel_size=1.0, water=True)
    assert _digest(c) == _digest(d) and _digest(c) != _digest(a)


def test_water_truth_is_consistent(wet):
    w = wet.water
    assert {"river", "ditch", "pond"} <= set(w.kind)
    assert w.crs == wet.crs and (w.area_m2 > 0).all()
    cm = wet.class_map
    total = 0
    for g, z, kind in zip(w.geometry, w.surface_m, w.kind):
        m = rasterio.features.rasterize([g], out_shape=wet.shape, transform=wet.transform).astype(bool)
        inside = m & (cm == CLASS_WATER)
        assert inside.sum() > 0.8 * m.sum(), kind
        total += inside.sum()
        # hydro-flattened: the DEM inside equals the level ...
        assert np.allclose(wet.dem[inside], z)
        # ... which is the pipeline's shore level (5th percentile on the 1 m ring)
        lev, n = shore_level(wet.dem, inside, dry=cm != CLASS_WATER, ring_px=2)
        assert n > 0 and lev == pytest.approx(z, abs=1e-4)
        # and lies below most of the shore: the local minimum of the terrain around it
        ring = rasterio.features.rasterize([g.buffer(3.0).difference(g.buffer(1.0))], out_shape=wet.shape,
                                           transform=wet.transform).astype(bool) & (cm != CLASS_WATER)
        assert np.mean(wet.dem[ring] >= z - 0.05) > 0.9, kind
    assert total == (cm == CLASS_WATER).sum()
    # water is not field or tree; no tree stands in the water
    assert not ((wet.field_id_map > 0) & (cm == CLASS_WATER)).any()
    assert not (wet.tree_canopy & (cm == CLASS_WATER)).any()
    assert (cm == CLASS_FIELD).any() and (cm == CLASS_TREE).any()
    # water is dark in NIR: NDWI clearly positive
    g = wet.rgb[..., 1].astype(float)
    nd = (g - wet.nir) / np.maximum(g + wet.nir, 1)
    assert np.median(nd[cm == CLASS_WATER]) > 0.3

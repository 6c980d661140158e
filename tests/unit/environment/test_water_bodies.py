"""Water bodies: polygons with a flat surface at the shore minimum (an extension beyond the paper)."""

import numpy as np
import pytest
from affine import Affine

from farm_pipeline.core.errors import InputError
from farm_pipeline.environment.water import water_bodies
from farm_pipeline.segmentation.water import detect_water, label_water_bodies
from farm_pipeline.synth.farm import generate_farm

CRS = "EPSG:32615"


def test_surface_at_the_shore_minimum_on_a_tilted_plane():
    n = 100
    rr, cc = np.mgrid[0:n, 0:n]
    dem = (200.0 + 0.02 * cc + 0.01 * rr).astype(np.float32)  # lowest towards the north-west
    pond = (rr - 50) ** 2 + (cc - 40) ** 2 <= 15**2
    dem[pond] = 150.0  # whatever the DEM says inside (noise, not hydro-flattened) is ignored
    rgb = np.zeros((n, n, 3), np.uint8)
    rgb[pond] = (30, 50, 60)
    tf = Affine(1, 0, 500000, 0, -1, 4600100)
    wb = water_bodies(label_water_bodies(pond), dem, rgb, tf, CRS)
    assert len(wb) == 1
    r = wb.iloc[0]
    shore = (((rr - 50) ** 2 + (cc - 40) ** 2) > 15**2) & (((rr - 50) ** 2 + (cc - 40) ** 2) <= 16.5**2)
    zmin = float(dem[shore].min())
    assert zmin <= r.surface_m <= zmin + 0.05
    assert r.area_m2 == pytest.approx(pond.sum())
    assert (r.red, r.green, r.blue) == (30, 50, 60)
    assert r.geometry.area == pytest.approx(pond.sum(), rel=0.05) and bool(r.anchored)
    assert wb.crs.to_epsg() == 32615
    # only bodies reaching into the core are kept; the anchor says whose core holds it
    far = water_bodies(label_water_bodies(pond), dem, rgb, tf, CRS, keep_in=(500060, 4600000, 500100, 4600100))
    assert len(far) == 0
    part = water_bodies(label_water_bodies(pond), dem, rgb, tf, CRS, keep_in=(500050, 4600000, 500100, 4600100))
    assert len(part) == 1 and not part.anchored.iloc[0]
    with pytest.raises(InputError, match="dem"):
        water_bodies(label_water_bodies(pond), dem[:50], rgb, tf, CRS)


def test_detected_levels_match_the_synthetic_truth():
    s = generate_farm(seed=8, size_m=256, pixel_size=0.5, water=True)
    m, _ = detect_water(s.rgb, s.pixel_size, nir=s.nir)
    wb = water_bodies(label_water_bodies(m), s.dem, s.rgb, s.transform, s.crs)
    assert len(wb) >= 2
    for g, z in zip(wb.geometry, wb.surface_m):
        ov = s.water.geometry.intersection(g).area
        assert ov.max() > 0.5 * g.area
        assert z == pytest.approx(float(s.water.surface_m.iloc[int(ov.argmax())]), abs=0.25)

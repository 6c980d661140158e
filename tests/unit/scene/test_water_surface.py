"""Flat water surfaces in the tile glb and the top-down render (an extension beyond the paper)."""

import geopandas as gpd
import numpy as np
import pytest
import shapely
from affine import Affine

from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.io.gltf import accessor_array, read_glb
from farm_pipeline.scene.build import build_tile_scene, water_surfaces
from farm_pipeline.scene.terrain import terrain_mesh

CRS = "EPSG:32615"
X0, Y0 = 500000.0, 4600000.0
GROUND = (170, 60, 50)
WATER = (30, 70, 120)
LEVEL = 199.5


def _scene():
    n = 80
    rr, cc = np.mgrid[0:n, 0:n]
    z = (200.0 + 0.02 * cc).astype(np.float32)
    pond_xy = shapely.Point(X0 + 32, Y0 + 32).buffer(12.0)
    z[(rr - 40) ** 2 + (cc - 40) ** 2 <= 12**2] = LEVEL - 0.3  # the bed, below the level
    dem = GeoRaster(z[None], Affine(1, 0, X0 - 8, 0, -1, Y0 + 72), CRS)
    b = (X0, Y0, X0 + 64, Y0 + 64)
    mesh = terrain_mesh(dem, b, grid_step_m=1.0)
    g = np.zeros((3, 64, 64), np.uint8)
    for k in range(3):
        g[k] = GROUND[k]
    ground = GeoRaster(g, Affine(1, 0, X0, 0, -1, Y0 + 64), CRS)
    wb = gpd.GeoDataFrame({"water_id": [1], "surface_m": [LEVEL], "red": [WATER[0]], "green": [WATER[1]],
                           "blue": [WATER[2]]}, geometry=[pond_xy], crs=CRS)
    return mesh, ground, wb, b, pond_xy


def test_water_surface_is_flat_at_its_level_and_covers_the_pond():
    mesh, _, wb, _, pond = _scene()
    w = water_surfaces(wb, mesh, lift_m=0.1)
    assert len(w.triangles) > 0
    assert np.allclose(w.positions[:, 2], LEVEL + 0.1)
    p = w.positions[w.triangles][:, :, :2]
    area = 0.5 * np.abs((p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1])
                        - (p[:, 2, 0] - p[:, 0, 0]) * (p[:, 1, 1] - p[:, 0, 1])).sum()
    assert area == pytest.approx(pond.area, rel=1e-6)
    # counter-clockwise seen from above (faces up)
    cross = (p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1]) - (p[:, 2, 0] - p[:, 0, 0]) * (p[:, 1, 1] - p[:, 0, 1])
    assert (cross > 0).all()
    assert len(water_surfaces(None, mesh).triangles) == 0


def test_tile_glb_has_the_water_node_and_the_render_shows_it():
    mesh, ground, wb, b, _ = _scene()
    ts = build_tile_scene(mesh, ground=ground, water_bodies=wb, tile_key="t")
    doc, binv = read_glb(ts.glb)
    node = next(nd for nd in doc["nodes"] if nd.get("name") == "water")
    prim = doc["meshes"][node["mesh"]]["primitives"][0]
    pos = accessor_array(doc, binv, prim["attributes"]["POSITION"]) * node["scale"][0] + node["translation"]
    assert np.allclose(pos[:, 1], LEVEL + 0.1, atol=0.01)  # glTF y up = absolute elevation
    assert ts.extras["water"] == {"bodies": 1, "triangles": ts.extras["water"]["triangles"]}
    pytest.importorskip("moderngl")
    from farm_pipeline.scene.render import render_topdown

    try:
        img = render_topdown(ts, b, (64, 64), supersample=1).astype(int)
    except Exception as exc:  # noqa: BLE001 - no headless EGL here
        pytest.skip(f"no EGL context: {exc}")
    assert np.abs(img[32, 32] - WATER).max() <= 6  # inside the pond: the water colour
    assert np.abs(img[4, 4] - GROUND).max() <= 6  # outside: the ground

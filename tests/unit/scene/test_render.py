"""Top-down orthographic renders: pixel alignment with the imagery grid, models drawn, grass colour kept."""

from __future__ import annotations

import geopandas as gpd
import numpy as np
import pytest
import shapely
from affine import Affine

from farm_pipeline.core.geo import GeoRaster, world_to_pixel
from farm_pipeline.scene.build import build_tile_scene
from farm_pipeline.scene.terrain import terrain_mesh

moderngl = pytest.importorskip("moderngl", reason="moderngl not installed (pip install moderngl==5.13.0)")

CRS = "EPSG:32615"
X0, Y0 = 500000.0, 4600000.0
GRASS = (100, 140, 60)


def _egl_ok():
    try:
        from farm_pipeline.scene.render import egl_context

        ctx = egl_context()
        ctx.release()
        return True
    except Exception:  # noqa: BLE001
        return False


pytestmark = pytest.mark.skipif(not _egl_ok(), reason="no headless EGL context (Mesa libEGL missing)")


def _flat_scene(trees=None, crops=None, roads=None, slope=0.0):
    n = 80
    z = np.fromfunction(lambda r, c: 200.0 + slope * c, (n, n)).astype(np.float32)
    dem = GeoRaster(z[None], Affine(1, 0, X0 - 8, 0, -1, Y0 + 72), CRS)
    b = (X0, Y0, X0 + 64, Y0 + 64)
    mesh = terrain_mesh(dem, b, grid_step_m=1.0)
    g = np.zeros((3, 64, 64), np.uint8)
    for k in range(3):
        g[k] = GRASS[k]
    ground = GeoRaster(g, Affine(1, 0, X0, 0, -1, Y0 + 64), CRS)
    return build_tile_scene(mesh, ground=ground, tree_points=trees, crop_instances=crops, road_edges=roads), b


def test_flat_grass_keeps_its_colour_and_covers_the_extent():
    from farm_pipeline.scene.render import render_topdown

    ts, b = _flat_scene()
    img = render_topdown(ts, b, (128, 128))
    assert img.shape == (128, 128, 3) and img.dtype == np.uint8
    assert np.abs(img.astype(int) - np.array(GRASS)).max() <= 3


def test_tree_drawn_from_its_model_at_the_right_pixel():
    from farm_pipeline.scene.render import render_topdown

    tx, ty = X0 + 20.0, Y0 + 44.0
    trees = gpd.GeoDataFrame({"crown_radius": [4.0], "height": [12.0], "species": ["oak"]},
                             geometry=[shapely.Point(tx, ty)], crs=CRS)
    ts, b = _flat_scene(trees=trees)
    img = render_topdown(ts, b, (128, 128)).astype(int)
    t = Affine(0.5, 0, b[0], 0, -0.5, b[3])
    c, r = world_to_pixel(t, tx, ty)
    c, r = int(c), int(r)
    diff = np.abs(img - np.array(GRASS)).sum(axis=2) > 20
    # the crown covers its centre, about pi r^2 of area, and nothing far away
    assert diff[r, c]
    yy, xx = np.nonzero(diff)
    assert abs(xx.mean() - c) < 2.5 and abs(yy.mean() - r) < 2.5
    area_m2 = diff.sum() * 0.25
    assert 0.5 * np.pi * 16 < area_m2 < 1.3 * np.pi * 16
    crown = img[diff]
    assert (crown[:, 1] >= crown[:, 0]).mean() > 0.9  # green foliage, not the ground texture


def test_trees_render_with_their_image_crown_colour_and_foliage_variant():
    """Issue 21: a tree's crown colour from the image (crown_r/g/b) reaches the render through the
    per-instance _COLOR_0 attribute; leaf states pick the model variant."""
    import cv2

    from farm_pipeline.scene.build import read_glb

    cols = [(60, 120, 45), (165, 120, 60), (120, 112, 104)]
    pos = [(X0 + 14.0, Y0 + 44.0), (X0 + 34.0, Y0 + 44.0), (X0 + 50.0, Y0 + 20.0)]
    trees = gpd.GeoDataFrame({"crown_radius": [4.0] * 3, "height": [12.0] * 3, "species": ["broadleaf_a"] * 3,
                              "crown_r": [c[0] for c in cols], "crown_g": [c[1] for c in cols],
                              "crown_b": [c[2] for c in cols], "leaf": ["leaf_on", "dry", "leaf_off"]},
                             geometry=[shapely.Point(*p) for p in pos], crs=CRS)
    ts, b = _flat_scene(trees=trees)
    doc, _ = read_glb(ts.glb)
    names = {n["extras"]["model_id"] for n in doc["nodes"] if "model_id" in n.get("extras", {})}
    assert names == {"tree_round_large", "tree_round_large_dry", "tree_round_large_bare"}
    from farm_pipeline.scene.render import render_topdown

    img = render_topdown(ts, b, (128, 128))
    t = Affine(0.5, 0, b[0], 0, -0.5, b[3])
    lab = cv2.cvtColor(img, cv2.COLOR_RGB2LAB).astype(float)
    for (x, y), want in zip(pos, cols):
        c, r = (int(v) for v in world_to_pixel(t, x, y))
        got = lab[r - 3:r + 4, c - 3:c + 4].reshape(-1, 3).mean(0)  # the crown top (2 m around the centre)
        ref = cv2.cvtColor(np.uint8([[want]]), cv2.COLOR_RGB2LAB)[0, 0].astype(float)
        d = (got - ref) * np.array([100 / 255, 1, 1])
        assert np.hypot.reduce(d) < 12, (want, img[r, c])  # CIE76 delta E


def test_render_extent_follows_the_requested_bounds_and_roads_align():
    from farm_pipeline.scene.render import render_topdown

    roads = gpd.GeoDataFrame({"width_m": [4.0]}, geometry=[shapely.LineString([(X0 + 32, Y0 - 5), (X0 + 32, Y0 + 70)])],
                             crs=CRS)
    ts, b = _flat_scene(roads=roads, slope=0.3)
    full = render_topdown(ts, b, (64, 64), supersample=1)
    road = np.abs(full.astype(int) - np.array(GRASS)).sum(axis=2) > 30
    cols = np.nonzero(road.mean(axis=0) > 0.9)[0]
    assert set(cols) == {30, 31, 32, 33}  # 4 m wide at 1 m pixels centred on x = 32
    # half the extent at the same pixel size shows the matching half of the image
    half = render_topdown(ts, (X0 + 16, Y0, X0 + 48, Y0 + 64), (64, 32), supersample=1)
    assert np.abs(half.astype(int) - full[:, 16:48].astype(int)).max() <= 2


def test_crops_render_with_their_own_colours():
    from farm_pipeline.scene.render import render_topdown

    g = np.random.default_rng(0)
    xs, ys = np.meshgrid(np.arange(X0 + 10, X0 + 30, 0.3), np.arange(Y0 + 10, Y0 + 30, 0.75))
    crops = gpd.GeoDataFrame({"crop": "corn", "vitality": 0.9, "yaw": g.uniform(0, np.pi, xs.size)},
                             geometry=gpd.points_from_xy(xs.ravel(), ys.ravel()), crs=CRS)
    ts, b = _flat_scene(crops=crops)
    img = render_topdown(ts, b, (128, 128)).astype(int)
    inner = img[72:108, 24:56].reshape(-1, 3)  # rows 10..28 m north of Y0, cols 12..28 m
    outer = img[:10, :].reshape(-1, 3)
    assert np.abs(outer - np.array(GRASS)).max() <= 3
    assert np.abs(inner - np.array(GRASS)).sum(axis=1).mean() > 20  # the field looks different from grass


def test_impostors_match_the_geometry_render_statistically():
    from farm_pipeline.scene.render import render_topdown

    g = np.random.default_rng(1)
    xs, ys = np.meshgrid(np.arange(X0 + 8, X0 + 56, 0.3), np.arange(Y0 + 8, Y0 + 56, 0.76))
    crops = gpd.GeoDataFrame({"crop": "corn", "vitality": 0.7, "yaw": np.pi / 2 + g.normal(0, 0.3, xs.size)},
                             geometry=gpd.points_from_xy(xs.ravel(), ys.ravel()), crs=CRS)
    ts, b = _flat_scene(crops=crops)
    geo = render_topdown(ts, b, (128, 128), impostors=False).astype(float)[24:104, 24:104]
    imp = render_topdown(ts, b, (128, 128), impostors=True).astype(float)[24:104, 24:104]
    assert np.abs(geo.mean(axis=(0, 1)) - imp.mean(axis=(0, 1))).max() < 4.0
    # and the crop cover differs clearly from bare grass in both
    assert np.abs(geo.mean(axis=(0, 1)) - np.array(GRASS)).max() > 15

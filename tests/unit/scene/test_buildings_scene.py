"""Farmsteads (issue 21 item 5, an extension beyond the paper): the farmsteads table from the
built-up layer, building meshes in the tile glb and the top-down render."""

import geopandas as gpd
import numpy as np
import pytest
import shapely
from affine import Affine

from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.environment.farmsteads import FARMSTEAD_COLUMNS, building_model, farmsteads
from farm_pipeline.io.gltf import accessor_array, read_glb
from farm_pipeline.scene.build import build_tile_scene
from farm_pipeline.scene.buildings import building_meshes
from farm_pipeline.scene.terrain import terrain_mesh

CRS = "EPSG:32615"
X0, Y0 = 500000.0, 4600000.0
GROUND = (90, 120, 60)
ROOF = (200, 40, 30)
YARD = (160, 150, 140)


def _raster():
    """64 x 64 m at 1 m: a yard (rows 10-49, cols 10-49) holding a 10 x 20 m red roof and a
    round 8 m bin."""
    cls = np.zeros((64, 64), np.uint8)
    bid = np.zeros((64, 64), np.int32)
    rgb = np.zeros((64, 64, 3), np.uint8)
    rgb[:] = GROUND
    cls[10:50, 10:50] = 4
    rgb[10:50, 10:50] = YARD
    bid[15:25, 15:35] = 1
    rgb[15:25, 15:35] = ROOF
    rr, cc = np.mgrid[0:64, 0:64]
    disc = (rr - 39.5) ** 2 + (cc - 39.5) ** 2 <= 16
    bid[disc] = 2
    rgb[disc] = (210, 210, 212)
    return cls, bid, rgb, Affine(1, 0, X0, 0, -1, Y0 + 64)


def test_farmsteads_table_shapes_colours_and_heights():
    cls, bid, rgb, tr = _raster()
    df = farmsteads(cls, bid, rgb, tr, CRS, keep_in=(X0, Y0, X0 + 64, Y0 + 64))
    assert list(df.columns) == FARMSTEAD_COLUMNS
    yard = df[df.kind == "yard"]
    bld = df[df.kind == "building"].sort_values("area_m2")
    assert len(yard) == 1 and len(bld) == 2
    assert yard.area_m2.iloc[0] == pytest.approx(1600.0)
    assert tuple(yard[["red", "green", "blue"]].iloc[0]) == YARD  # median outside the buildings
    bin_, barn = bld.iloc[0], bld.iloc[1]
    assert barn["shape"] == "gable" and tuple(barn[["red", "green", "blue"]]) == ROOF
    assert barn.area_m2 == pytest.approx(200.0, rel=0.02)
    assert barn.ridge_deg == pytest.approx(0.0, abs=1.0) or barn.ridge_deg == pytest.approx(180.0, abs=1.0)
    assert 3.0 <= barn.eave_m < barn.height_m
    # 10 m wide at 25 degrees: the ridge 2.33 m above the eave
    assert barn.height_m - barn.eave_m == pytest.approx(5.0 * np.tan(np.radians(25.0)), rel=1e-6)
    assert bin_["shape"] == "round" and bin_.height_m > bin_.eave_m > 4.0
    assert (df.farmstead_id == 1).all() and df.anchored.all() and df.crs.to_epsg() == 32615
    # nothing built: an empty table with the same columns
    empty = farmsteads(np.zeros_like(cls), np.zeros_like(bid), rgb, tr, CRS)
    assert len(empty) == 0 and list(empty.columns) == FARMSTEAD_COLUMNS


def test_building_model_irregular_footprint_is_flat():
    L_shape = shapely.Polygon([(0, 0), (20, 0), (20, 6), (6, 6), (6, 20), (0, 20)])
    shp, fp, eave, height, _ = building_model(L_shape)
    assert shp == "flat" and fp.equals(L_shape) and eave == height


def _scene():
    z = np.full((80, 80), 300.0, np.float32)
    dem = GeoRaster(z[None], Affine(1, 0, X0 - 8, 0, -1, Y0 + 72), CRS)
    b = (X0, Y0, X0 + 64, Y0 + 64)
    mesh = terrain_mesh(dem, b, grid_step_m=1.0)
    g = np.zeros((3, 64, 64), np.uint8)
    for k in range(3):
        g[k] = YARD[k]
    ground = GeoRaster(g, Affine(1, 0, X0, 0, -1, Y0 + 64), CRS)
    cls, bid, rgb, tr = _raster()
    return mesh, ground, farmsteads(cls, bid, rgb, tr, CRS, keep_in=b), b


def test_building_meshes_are_closed_above_ground_and_face_outwards():
    mesh, _, df, _ = _scene()
    m = building_meshes(df, mesh)
    assert len(m.triangles) > 0
    z = m.positions[:, 2]
    barn = df[(df.kind == "building") & (df["shape"] == "gable")].iloc[0]
    assert z.min() == pytest.approx(300.0 - 0.3)
    assert z.max() == pytest.approx(300.0 + df.height_m.max(), abs=1e-6)
    p = m.positions[m.triangles]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    ctr = np.array([X0 + 25, Y0 + 44.0])  # the barn: x 15-35, rows 15-25 (y 39-49)
    tri_c = p.mean(1)
    in_barn = (np.abs(tri_c[:, 0] - ctr[0]) <= 10.01) & (np.abs(tri_c[:, 1] - ctr[1]) <= 5.01)
    out = tri_c[:, :2] - ctr
    outward = (n[:, 0] * out[:, 0] + n[:, 1] * out[:, 1]) + n[:, 2] * 1e3
    assert (outward[in_barn] > 0).all()  # walls face out, roofs up
    # the barn's ridge runs along its long (x) side, 20 m long, at the barn's height
    top = p[in_barn].reshape(-1, 3)
    ridge = top[np.isclose(top[:, 2], 300.0 + barn.height_m)]
    assert np.ptp(ridge[:, 0]) == pytest.approx(20.0, abs=0.01) and np.ptp(ridge[:, 1]) < 0.01
    assert len(building_meshes(None, mesh).triangles) == 0


def test_tile_glb_has_the_buildings_node_and_the_render_shows_the_roof():
    mesh, ground, df, b = _scene()
    ts = build_tile_scene(mesh, ground=ground, farmsteads=df, tile_key="t")
    doc, binv = read_glb(ts.glb)
    node = next(nd for nd in doc["nodes"] if nd.get("name") == "buildings")
    prim = doc["meshes"][node["mesh"]]["primitives"][0]
    pos = accessor_array(doc, binv, prim["attributes"]["POSITION"]) * node["scale"][0] + node["translation"]
    assert pos[:, 1].max() > 300.0 + 5.0  # glTF y up: the roofs stand above the ground
    assert ts.extras["buildings"]["count"] == 2
    pytest.importorskip("moderngl")
    from farm_pipeline.scene.render import render_topdown

    try:
        img = render_topdown(ts, b, (64, 64), supersample=1).astype(int)
    except Exception as exc:  # noqa: BLE001 - no headless EGL here
        pytest.skip(f"no EGL context: {exc}")
    # the barn's roof (rows 15-25, cols 15-35): red, shaded by the roof planes' light
    roof = img[16:24, 17:33].reshape(-1, 3)
    assert (roof[:, 0] > roof[:, 1] + 60).mean() > 0.9
    assert np.abs(img[55, 55] - YARD).max() <= 8  # the yard ground outside


def test_bad_input_is_a_clear_error():
    from farm_pipeline.core.errors import InputError

    cls, bid, rgb, tr = _raster()
    with pytest.raises(InputError, match="building_id"):
        farmsteads(cls, bid[:10], rgb, tr, CRS)
    with pytest.raises(InputError, match="rgb"):
        farmsteads(cls, bid, rgb[:10], tr, CRS)
    mesh, _, df, _ = _scene()
    with pytest.raises(InputError, match="height_m"):
        building_meshes(df.drop(columns="height_m"), mesh)


def test_buildings_survive_the_tile_content_split():
    from farm_pipeline.io.tiles3d import split_tile_contents, tile_content_files, tile_glb_from_contents

    mesh, ground, df, _ = _scene()
    ts = build_tile_scene(mesh, ground=ground, farmsteads=df, tile_key="t")
    parts = split_tile_contents(ts.glb, "t")
    base = next(c for c in parts if c.name == "base")
    assert any(nd.get("name") == "buildings" for nd in read_glb(base.glb)[0]["nodes"])
    files = tile_content_files(ts.glb, "t")
    whole = tile_glb_from_contents(lambda name: files[name])
    assert any(nd.get("name") == "buildings" for nd in read_glb(whole)[0]["nodes"])

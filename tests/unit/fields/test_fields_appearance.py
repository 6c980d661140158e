"""Vitality calibrated against the plant models' top-down appearance (sec. 5.3, fields.appearance)."""

import numpy as np
import pytest
from affine import Affine

from farm_pipeline.fields.appearance import appearance_curve, calibrated_vitality
from farm_pipeline.fields.matching import builtin_templates, grvi, load_crop_table, match_fields

from tests.unit.scene.test_render import _egl_ok

needs_gl = pytest.mark.skipif(not _egl_ok(), reason="no headless EGL context (Mesa libEGL missing)")


@needs_gl
def test_canopy_cover_grows_with_vitality_and_soil_shows_through():
    table = load_crop_table()
    for name in ("corn", "soybean", "wheat"):
        c = appearance_curve(table[name], 0.5)
        assert c.v[0] == 0.0 and c.v[-1] == 1.0 and len(c.v) >= 5
        assert np.all((c.bare >= 0) & (c.bare <= 1)) and np.isfinite(c.plant).all()
        assert c.cover[-1] > c.cover[0] + 0.15, (name, c.cover)
        # over a magenta ground the dense green canopy of a vigorous crop hides the ground's red/blue
        lo, hi = c.predict((255, 0, 255))[[0, -1]]
        if name != "wheat":  # (ripe wheat is yellow)
            assert lo[0] > hi[0] and lo[2] > hi[2] and hi[1] > lo[1], (name, lo, hi)
        # the prediction is linear in the ground colour with slope 1 - cover
        d = c.predict((200, 200, 200)) - c.predict((100, 100, 100))
        np.testing.assert_allclose(d, 100 * c.bare[:, None].repeat(3, 1))
    assert appearance_curve(table["bare_soil"], 0.5) is None and appearance_curve(table["harvested"], 0.5) is None


@needs_gl
def test_vitality_of_a_rendered_field_is_recovered():
    """Analysis by synthesis: render plants of known vitality, read the vitality back."""
    from farm_pipeline.fields.placement import place_plants, plants_to_geodataframe
    from farm_pipeline.core.geo import GeoRaster
    from farm_pipeline.scene.render import render_topdown
    from farm_pipeline.scene.build import build_tile_scene
    from farm_pipeline.scene.terrain import terrain_mesh

    table = load_crop_table()
    crop = table["soybean"]
    px, H, W = 0.5, 64, 96
    tr = Affine(px, 0, 600000.0, 0, -px, 4500000.0 + H * px)
    truth = np.full((H, W), 0.1, np.float32)
    truth[:, W // 2:] = 0.9
    rs = crop.row_spacing_m / px
    strands = [np.array([[c, -1.0], [c, H + 1.0]]) for c in np.arange(rs / 2, W, rs)]
    df = place_plants(strands, np.ones((H, W), bool), crop, px, 1, truth, np.random.default_rng(3), tr, 1,
                      dem=np.zeros((H, W)))
    bounds = (tr.c, tr.f - H * px, tr.c + W * px, tr.f)
    dem = GeoRaster(np.zeros((1, H, W), np.float32), tr, "EPSG:32615", band_names=("elevation",))
    soil = (122, 100, 76)
    ground = GeoRaster(np.broadcast_to(np.array(soil, np.uint8)[:, None, None], (3, H, W)).copy(), tr, "EPSG:32615",
                       band_names=("red", "green", "blue"))
    scene = build_tile_scene(terrain_mesh(dem, bounds), ground=ground,
                             crop_instances=plants_to_geodataframe(df, "EPSG:32615"), tile_key="t")
    img = render_topdown(scene, bounds=bounds, shape=(H, W), supersample=2)
    ids = np.ones((H, W), np.int32)
    v = calibrated_vitality(img, ids, {1: "soybean"}, table, px, soil)
    left, right = np.nanmedian(v[8:-8, 8:W // 2 - 8]), np.nanmedian(v[8:-8, W // 2 + 8:-8])
    assert left < 0.35 and right > 0.65, (left, right)
    # bare soil and non-fields carry no vitality
    v2 = calibrated_vitality(img, ids, {1: "bare_soil"}, table, px, soil)
    assert np.isnan(v2).all()


def test_green_field_is_never_matched_to_a_crop_without_plants():
    table = load_crop_table()
    T = builtin_templates()
    soil = next(t for t in T if t.name == "bare_soil").rgb
    n = soil.shape[0]
    img = np.zeros((n, 2 * n, 3), np.uint8)
    img[:, :n] = soil
    green = soil[..., [1, 0, 2]].copy()  # the same texture with red and green swapped: GRVI > 0
    img[:, n:] = green
    ids = np.zeros(img.shape[:2], np.int32)
    ids[:, :n], ids[:, n:] = 1, 2
    assert grvi(soil) < 0 < grvi(green)
    df = match_fields(img, ids, T[0].pixel_size, T, crop_table=table).set_index("field_id")
    assert df.loc[1, "subcategory"] == "bare_soil" and df.loc[1, "note"] == ""
    assert table[df.loc[2, "subcategory"]].plant_spacing_m is not None
    if df.loc[2, "note"]:
        assert "GRVI" in df.loc[2, "note"]
    # the texture ranking alone is unchanged without the crop table
    raw = match_fields(img, ids, T[0].pixel_size, T).set_index("field_id")
    assert raw.loc[1, "subcategory"] == "bare_soil"


def test_without_gl_the_calibrated_vitality_fails_instead_of_switching_method(monkeypatch, tmp_path):
    import farm_pipeline.fields.appearance as ap
    from farm_pipeline.core.errors import ConfigError
    from farm_pipeline.fields.layout import FieldPLMParams, field_vitality
    from farm_pipeline.fields.vitality import vitality_map

    def no_gl(*a, **k):
        raise ap.RenderUnavailable("cannot measure the plant appearance: no headless GL context (libEGL missing)")

    monkeypatch.setattr(ap, "_measure_many_isolated", no_gl)  # every measurement goes through it
    monkeypatch.setattr(ap, "_MEM", {})
    monkeypatch.setenv("FARM_CACHE_DIR", str(tmp_path))
    rng = np.random.default_rng(0)
    rgb = rng.integers(40, 200, (48, 48, 3)).astype(np.uint8)
    ids = np.zeros((48, 48), np.int32)
    ids[4:44, 4:44] = 1
    table = load_crop_table()
    with pytest.raises(ConfigError, match="headless GL context.*vitality_method: decolorize"):
        field_vitality(rgb, ids, {1: "corn"}, table, 0.5)
    # the paper's method is what runs when it is asked for, GL or not
    v = field_vitality(rgb, ids, {1: "corn"}, table, 0.5, FieldPLMParams(vitality_method="decolorize"))
    np.testing.assert_array_equal(v, vitality_map(rgb, ids, {1: "corn"}))


@needs_gl
def test_curves_of_several_crops_are_measured_in_one_child_like_one_each(monkeypatch, tmp_path):
    """prefetch_curves measures every missing crop in one child process (issue 19), and each
    curve equals the one a child of its own measures."""
    import farm_pipeline.fields.appearance as ap

    table = load_crop_table()
    crops = [c for c in table.values() if c.has_plants and c.vitality][:2]
    assert len(crops) == 2
    monkeypatch.setattr(ap, "_MEM", {})
    monkeypatch.setenv("FARM_CACHE_DIR", str(tmp_path))
    calls = []
    real = ap._measure_many_isolated

    def spy(cs, *a, **k):
        calls.append([c.name for c in cs])
        return real(cs, *a, **k)

    monkeypatch.setattr(ap, "_measure_many_isolated", spy)
    ap.prefetch_curves(crops + [crops[0]], 2.0, levels=5)
    assert calls == [[c.name for c in crops]]
    ap.prefetch_curves(crops, 2.0, levels=5)  # cached: no child
    assert len(calls) == 1
    one = real([crops[1]], 5, 2.0)[0]
    got = ap.appearance_curve(crops[1], 2.0, levels=5)
    np.testing.assert_array_equal(got.plant, one.plant)
    np.testing.assert_array_equal(got.bare, one.bare)


@needs_gl
def test_ripe_field_is_drawn_ripe_and_a_green_one_is_not():
    """Issue 21: the fit decides per field between the growing and the ripe models; a field
    rendered from ripe wheat models is found ripe, one rendered from green wheat is not."""
    from farm_pipeline.fields.placement import place_plants, plants_to_geodataframe
    from farm_pipeline.core.geo import GeoRaster
    from farm_pipeline.scene.render import render_topdown
    from farm_pipeline.scene.build import build_tile_scene
    from farm_pipeline.scene.terrain import terrain_mesh

    table = load_crop_table()
    crop = table["wheat"]
    assert crop.ripe_stage == 3
    px, H, W = 0.5, 48, 96
    tr = Affine(px, 0, 600000.0, 0, -px, 4500000.0 + H * px)
    rs = crop.row_spacing_m / px
    strands = [np.array([[c, -1.0], [c, H + 1.0]]) for c in np.arange(rs / 2, W, rs)]
    ids = np.ones((H, W), np.int32)
    ids[:, W // 2:] = 2
    v = np.full((H, W), 0.8, np.float32)
    ripe_truth = (ids == 2).astype(np.float32)
    df = place_plants(strands, np.ones((H, W), bool), crop, px, 1, v, np.random.default_rng(5), tr, 1,
                      dem=np.zeros((H, W)), ripe=ripe_truth)
    assert set(df.loc[df["x"] > tr.c + W * px / 2 + 1, "stage"]) == {3}
    assert set(df.loc[df["x"] < tr.c + W * px / 2 - 1, "stage"]) == {2}
    bounds = (tr.c, tr.f - H * px, tr.c + W * px, tr.f)
    dem = GeoRaster(np.zeros((1, H, W), np.float32), tr, "EPSG:32615", band_names=("elevation",))
    soil = (122, 100, 76)
    ground = GeoRaster(np.broadcast_to(np.array(soil, np.uint8)[:, None, None], (3, H, W)).copy(), tr, "EPSG:32615",
                       band_names=("red", "green", "blue"))
    scene = build_tile_scene(terrain_mesh(dem, bounds), ground=ground,
                             crop_instances=plants_to_geodataframe(df, "EPSG:32615"), tile_key="t")
    img = render_topdown(scene, bounds=bounds, shape=(H, W), supersample=2)
    vit, ripe = calibrated_vitality(img, ids, {1: "wheat", 2: "wheat"}, table, px, soil, return_ripe=True)
    assert np.all(ripe[ids == 1] == 0) and np.all(ripe[ids == 2] == 1)
    assert np.isfinite(vit).all()
    # the ripe models' colour is golden, not green: the ripe half is redder than the green half
    assert img[:, W // 2 + 8:-8, 0].mean() > img[:, 8:W // 2 - 8, 0].mean() + 15
    # without the ripe models (a crop without ripe_stage) nothing is drawn ripe
    plain = {**table, "wheat": crop.model_copy(update={"ripe_stage": None})}
    _, ripe0 = calibrated_vitality(img, ids, {1: "wheat", 2: "wheat"}, plain, px, soil, return_ripe=True)
    assert np.all(ripe0[np.isfinite(ripe0)] == 0)

"""Crop templates and texture matching (paper sec. 5.1)."""

import numpy as np
import pytest

from farm_pipeline.core.config import region_from_dict
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.fields.matching import (BUILTIN_CROPS, builtin_templates, load_crop_table, match_fields,
                                            region_templates, template_from_window)


def test_crop_table_has_the_six_subcategories():
    t = load_crop_table()
    assert set(BUILTIN_CROPS) <= set(t)
    assert t["corn"].stages == [(0.0, 0.3, 1), (0.3, 1.0, 2)]
    assert not t["harvested"].vitality and t["bare_soil"].plant_spacing_m is None
    assert all(t[c].row_spacing_m > 0 for c in BUILTIN_CROPS)
    t2 = load_crop_table(overrides={"corn": {"row_spacing_m": 0.5}, "cotton": {"row_spacing_m": 1.0}})
    assert t2["corn"].row_spacing_m == 0.5 and "cotton" in t2
    with pytest.raises(ConfigError, match="crops.corn"):
        load_crop_table(overrides={"corn": {"row_spacing_m": -1}})
    with pytest.raises(ConfigError, match="crops.corn"):
        load_crop_table(overrides={"corn": {"stages": [[0.5, 0.2, 1]]}})


def test_builtin_templates_are_square_patches():
    T = builtin_templates()
    assert [t.name for t in T] == list(BUILTIN_CROPS)
    for t in T:
        assert t.rgb.ndim == 3 and t.rgb.shape[0] == t.rgb.shape[1] >= 64 and t.rgb.dtype == np.uint8
    assert [t.name for t in builtin_templates(["corn", "wheat"])] == ["corn", "wheat"]
    with pytest.raises(ConfigError):
        builtin_templates(["cotton"])


def test_rotated_template_patches_match_their_own_template():
    T = builtin_templates()
    n = T[0].rgb.shape[0]
    img = np.zeros((2 * n, 3 * n, 3), np.uint8)
    ids = np.zeros(img.shape[:2], np.int32)
    for i, t in enumerate(T):
        r, c = divmod(i, 3)
        img[r * n:(r + 1) * n, c * n:(c + 1) * n] = np.rot90(t.rgb)  # rows run the other way
        ids[r * n + 2:(r + 1) * n - 2, c * n + 2:(c + 1) * n - 2] = i + 1
    df = match_fields(img, ids, T[0].pixel_size, T)
    assert df["subcategory"].tolist() == list(BUILTIN_CROPS)
    sims = df[[f"sim_{c}" for c in BUILTIN_CROPS]].to_numpy()
    assert (np.argmax(sims, 1) == np.arange(6)).all()
    assert np.allclose(df["similarity"], sims.max(1))


def test_small_field_gets_a_note_not_a_crash():
    T = builtin_templates(["corn", "wheat"])
    img = np.full((64, 64, 3), 120, np.uint8)
    ids = np.zeros((64, 64), np.int32)
    ids[10:13, 10:13] = 4
    df = match_fields(img, ids, 0.5, T)
    assert df.loc[0, "subcategory"] is None and "too small" in df.loc[0, "note"]
    with pytest.raises(InputError):
        match_fields(img, ids, 0.5, [])


def test_template_windows_of_the_region_image(tmp_path):
    from tests.conftest import random_rgb, write_tif

    write_tif(tmp_path / "image.tif", random_rgb(100, 120))
    cfg = region_from_dict({"name": "r", "imagery": "image.tif",
                            "templates": [{"name": "cotton", "col": 10, "row": 20, "size": 32, "crop": "corn"}],
                            "template_subset": ["cotton", "wheat"]}, base_dir=str(tmp_path))
    T = region_templates(cfg)
    assert [t.name for t in T] == ["cotton", "wheat"] and T[0].crop == "corn" and T[0].rgb.shape == (32, 32, 3)
    bad = region_from_dict({"name": "r", "imagery": "image.tif",
                            "templates": [{"name": "x", "col": 100, "row": 20, "size": 32, "crop": "corn"}]},
                           base_dir=str(tmp_path))
    with pytest.raises(ConfigError, match="outside"):
        region_templates(bad)
    with pytest.raises(ConfigError, match="outside"):
        template_from_window(np.zeros((50, 50, 3), np.uint8), "x", 40, 40, 20, 1.0)
    sub = region_from_dict({"name": "r", "imagery": "image.tif", "template_subset": ["maize"]},
                           base_dir=str(tmp_path))
    with pytest.raises(ConfigError, match="maize"):
        region_templates(sub)


@pytest.mark.slow
def test_synthetic_scene_subcategory_accuracy():
    from farm_pipeline.synth.farm import generate_farm

    sc = generate_farm(seed=2, size_m=512.0, pixel_size=0.5)
    df = match_fields(sc.rgb, sc.field_id_map, 0.5, builtin_templates())
    truth = dict(zip(sc.fields.field_id, sc.fields.crop))
    acc = np.mean([truth[f] == s for f, s in zip(df.field_id, df.subcategory)])
    assert acc >= 0.85


def test_scene_templates_replace_library_patches_and_set_the_ground():
    """Sec. 5.1's representative square per crop, cut from the scene: a bare field whose soil is much
    lighter than the library's gets its own soil colour as ground; planted fields get the tile's soil."""
    from farm_pipeline.fields.matching import classify_fields

    table = load_crop_table()
    T = builtin_templates()
    lib = {t.name: t.rgb for t in T}
    n = lib["bare_soil"].shape[0]
    light_soil = np.clip(lib["bare_soil"].astype(int) + 70, 0, 255).astype(np.uint8)
    img = np.zeros((n, 3 * n, 3), np.uint8)
    img[:, :n], img[:, n:2 * n], img[:, 2 * n:] = light_soil, lib["soybean"], lib["corn"]
    ids = np.zeros(img.shape[:2], np.int32)
    ids[:, :n], ids[:, n:2 * n], ids[:, 2 * n:] = 1, 2, 3
    df, used = classify_fields(img, ids, T[0].pixel_size, T, table, soil_colour=(1.0, 2.0, 3.0))
    df = df.set_index("field_id")
    assert df.loc[1, "subcategory"] == "bare_soil" and df.loc[1, "template_source"] == "scene field 1"
    g1 = df.loc[1, ["ground_r", "ground_g", "ground_b"]].to_numpy(float)
    inner = light_soil[n // 2 - 8:n // 2 + 8, n // 2 - 8:n // 2 + 8].reshape(-1, 3).mean(0)
    np.testing.assert_allclose(g1, inner, atol=12)  # its own representative square, not the library's brown
    assert np.abs(g1 - lib["bare_soil"].reshape(-1, 3).mean(0)).max() > 40
    for f in (2, 3):  # planted fields stand on the tile's soil: the scene's bare-soil template colour
        assert table[df.loc[f, "crop"]].plant_spacing_m is not None
        np.testing.assert_allclose(df.loc[f, ["ground_r", "ground_g", "ground_b"]].to_numpy(float), g1, atol=1e-3)
    # a region's own windows are never replaced; without a bare-soil exemplar the default soil is used
    own = [template_from_window(img, "soybean", n, 0, n, T[0].pixel_size)]
    df2, used2 = classify_fields(img[:, n:], ids[:, n:], T[0].pixel_size, own + T[1:], table,
                                 soil_colour=(1.0, 2.0, 3.0))
    assert used2[0] is own[0]
    assert (df2[["ground_r", "ground_g", "ground_b"]].to_numpy(float) == [1.0, 2.0, 3.0]).all()

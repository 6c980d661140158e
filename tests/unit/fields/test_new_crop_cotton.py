"""Adding a new crop is configuration, not code (paper sec. 7, the cotton example; docs/new_crop_cotton.md).

A synthetic region is written; its config declares a 'cotton' crop (two growth stages with
vitality thresholds, row and plant spacing, the procedural cotton models) and a cotton
template as a square window of its own image, inside one field.  That field must then be
matched to cotton and its plants get the cotton stage models.
"""

import numpy as np
import yaml

from farm_pipeline.scene import plants
from farm_pipeline.core.config import load_region
from farm_pipeline.fields.matching import load_crop_table, match_fields, region_templates, stage_of
from farm_pipeline.io.raster import region_grid, read_tile_imagery

COTTON = {"row_spacing_m": 0.96, "plant_spacing_m": 0.1, "coverage_radius_m": 0.3,
          "stages": [[0.0, 0.5, 1], [0.5, 1.0, 2]], "stage_height_m": {1: 0.9, 2: 1.2},
          "model": "cotton_v1", "vitality": True}


def test_cotton_declared_in_config_is_matched_and_modelled(tmp_path):
    from farm_pipeline.synth.farm import write_synthetic_region

    scene = write_synthetic_region(tmp_path, name="cotton_demo", seed=5, size_m=256, pixel_size=1.0,
                                   tile_size_m=256, halo_m=0)
    fid_map = scene.field_id_map
    # the template window: a 24 px square well inside the largest soybean/corn field
    ids, counts = np.unique(fid_map[fid_map > 0], return_counts=True)
    crops = dict(zip(scene.fields.field_id, scene.fields.crop))
    planted = [(c, i) for i, c in zip(ids, counts) if crops[i] in ("soybean", "corn", "sugarcane")]
    _, target = max(planted)
    from scipy.ndimage import distance_transform_edt

    d = distance_transform_edt(fid_map == target)
    r, c = np.unravel_index(np.argmax(d), d.shape)
    assert d[r, c] > 14
    cfg_path = tmp_path / "region.yaml"
    cfg = yaml.safe_load(cfg_path.read_text())
    cfg.update({"crops": {"cotton": COTTON},
                "templates": [{"name": "cotton", "col": int(c - 12), "row": int(r - 12), "size": 24}],
                "template_subset": ["cotton", "wheat", "harvested", "bare_soil"]})
    cfg_path.write_text(yaml.safe_dump(cfg))
    region = load_region(cfg_path)

    table = load_crop_table(overrides=region.crops)
    assert table["cotton"].row_spacing_m == 0.96 and table["cotton"].stages[1] == (0.5, 1.0, 2)
    templates = region_templates(region, table)
    assert [t.name for t in templates] == ["cotton", "wheat", "harvested", "bare_soil"]

    _, grid = region_grid(region)
    img = read_tile_imagery(region, grid.tile(0, 0))
    df = match_fields(img.rgb(), fid_map, img.pixel_size, templates)
    row = df.set_index("field_id").loc[target]
    assert row["subcategory"] == "cotton" and row["crop"] == "cotton"
    assert row["sim_cotton"] > max(row["sim_wheat"], row["sim_harvested"], row["sim_bare_soil"])

    # growth stages from the declared vitality thresholds, and the procedural cotton models
    v = np.array([0.2, 0.45, 0.55, 0.9])
    assert stage_of(v, table["cotton"].stages).tolist() == [1, 1, 2, 2]
    codes, model_ids = plants.assign_crop_models(["cotton"] * 4, v)
    names = [model_ids[k] for k in codes]
    assert all(n.startswith("cotton_stage1") for n in names[:2]) and all(n.startswith("cotton_stage2") for n in names[2:])
    m = plants.get_model(names[0])
    assert m.kind == "crop" and 20 < len(m.indices) < 1000 and m.model_id.startswith("cotton")


def test_train_command_accepts_user_labelled_fields(tmp_path):
    """The classifier is retrained on a few user-labelled fields with the same `train` command."""
    import json

    import cv2
    import pytest

    from farm_pipeline.segmentation.classifier import labelled_scene
    from farm_pipeline.core.errors import InputError
    from farm_pipeline.synth.farm import generate_farm

    sc = generate_farm(seed=4, size_m=128, pixel_size=1.0)
    cv2.imwrite(str(tmp_path / "img.png"), cv2.cvtColor(sc.rgb, cv2.COLOR_RGB2BGR))
    gj = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"class": "field"},
         "geometry": {"type": "Polygon", "coordinates": [[[10, 10], [60, 10], [60, 50], [10, 50], [10, 10]]]}},
        {"type": "Feature", "properties": {"class": "tree"},
         "geometry": {"type": "Polygon", "coordinates": [[[70, 70], [90, 70], [90, 90], [70, 90], [70, 70]]]}}]}
    (tmp_path / "lab.geojson").write_text(json.dumps(gj))
    s = labelled_scene(f"{tmp_path / 'img.png'},1.0,{tmp_path / 'lab.geojson'}")
    t = s["truth"]
    assert t[30, 30] == 1 and t[80, 80] == 2 and t[5, 5] == 255 and s["pixel_size"] == 1.0
    with pytest.raises(InputError, match="PIXEL_SIZE"):
        labelled_scene("only,two")
    (tmp_path / "empty.geojson").write_text('{"type": "FeatureCollection", "features": []}')
    with pytest.raises(InputError, match="no polygon"):
        labelled_scene(f"{tmp_path / 'img.png'},1.0,{tmp_path / 'empty.geojson'}")

"""One crop registry, crops named by crop (issue 20, points 1 and 2), through the Dagster assets.

A synthetic region's config declares a crop that exists only there (``oats``, drawn with the
``wheat_v1`` model family) with a template window in one field, and a second template window
whose name differs from its crop (``patch_b``, crop ``corn``) in another field.  Through
``materialize()`` of template matching -> strands -> vitality -> crop_instances -> tile_scene:

* the ``patch_b`` field gets corn's row spacing, corn plants and a finite vitality (the
  stages look the crop up, not the template name);
* the ``oats`` field gets oats plants whose models are the wheat family at oats' own
  stages, and the tile scene instances them.

The layers are the synthetic truth (a stand-in ``layer_masks``), so the test checks the crop
wiring, not segmentation.
"""

import numpy as np
import pytest
import yaml
from dagster import DagsterInstance, asset, materialize

from assets.fields import crop_instances, field_subcategories, orientation_map, strands, tile_fields, vitality_map
from assets.ingest import elevation_tile, imagery_tile
from assets.partitions import TILES, tiles_partitions
from assets.scene import AVAILABLE_INPUTS, terrain_mesh, tile_scene
from assets.segmentation import field_polygons
from farm_pipeline.core.croptable import field_crops, load_crop_table
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.io.raster import read_geoparquet, read_geotiff
from resources import FarmArtifactIOManager, RegionCatalog

OATS = {"row_spacing_m": 0.2, "plant_spacing_m": 0.12, "coverage_radius_m": 0.15,
        "stages": [[0.0, 0.6, 1], [0.6, 1.0, 2]], "stage_height_m": {1: 0.35, 2: 0.8},
        "model": "wheat_v1", "vitality": True}
_FIELD_TIF = None


def test_config_crop_models_use_its_family_and_stages():
    from farm_pipeline.scene import plants

    table = load_crop_table(overrides={"oats": OATS})
    codes, ids = plants.assign_crop_models(["oats", "oats", "wheat"], [0.5, 0.7, 0.5], crops=table)
    assert [ids[c] for c in codes] == ["oats_stage1_v2", "oats_stage2_v0", "wheat_stage2_v0"]
    m = plants.get_model("oats_stage1_v2", table)
    assert m.kind == "crop" and m.params["crop"] == "oats"
    assert m.params["vitality"] == pytest.approx(0.5)  # the bin's vitality in oats' stage 1 (0, 0.6)
    with pytest.raises(Exception, match="model family|no plant model family"):
        load_crop_table(overrides={"rye": dict(OATS, model="rye_v9")})


@asset(partitions_def=tiles_partitions)
def layer_masks(imagery_tile: GeoRaster) -> GeoRaster:
    import rasterio
    from rasterio.windows import from_bounds

    import tests.unit.core.test_crop_registry as me

    with rasterio.open(me._FIELD_TIF) as src:
        w = from_bounds(*imagery_tile.bounds, transform=src.transform)
        fid = src.read(1, window=w, boundless=True, fill_value=0).astype(np.int32)
    return GeoRaster(np.stack([(fid > 0).astype(np.int32), fid, np.zeros_like(fid)]), imagery_tile.transform,
                     imagery_tile.crs, band_names=("class", "field_id", "tree_region_id"), valid=imagery_tile.valid)


@asset(partitions_def=tiles_partitions)
def grass_layer(imagery_tile: GeoRaster) -> GeoRaster:
    return GeoRaster(imagery_tile.data[:3].copy(), imagery_tile.transform, imagery_tile.crs,
                     band_names=("red", "green", "blue"))


def _empty_points(imagery_tile, cols):
    import geopandas as gpd

    return gpd.GeoDataFrame({c: [] for c in cols}, geometry=gpd.points_from_xy([], []), crs=imagery_tile.crs)


@asset(partitions_def=tiles_partitions)
def tree_points(imagery_tile: GeoRaster):
    return _empty_points(imagery_tile, ["height_m", "crown_radius_m"])


@asset(partitions_def=tiles_partitions)
def tile_roads(imagery_tile: GeoRaster):
    import geopandas as gpd

    return gpd.GeoDataFrame({"width_m": []}, geometry=gpd.GeoSeries([], crs=imagery_tile.crs), crs=imagery_tile.crs)


def _window(fid_map, target):
    from scipy.ndimage import distance_transform_edt

    d = distance_transform_edt(fid_map == target)
    r, c = np.unravel_index(np.argmax(d), d.shape)
    assert d[r, c] > 14
    return {"col": int(c - 12), "row": int(r - 12), "size": 24}


@pytest.mark.slow
def test_config_crop_and_renamed_template_through_the_assets(tmp_path, monkeypatch):
    import tests.unit.core.test_crop_registry as me
    from farm_pipeline.synth.farm import write_synthetic_region

    scene = write_synthetic_region(tmp_path / "r", name="oats_demo", seed=5, size_m=256, pixel_size=1.0,
                                   tile_size_m=256, halo_m=0)
    monkeypatch.setattr(me, "_FIELD_TIF", str(tmp_path / "r" / "truth" / "field_id.tif"))
    fid_map = scene.field_id_map
    ids, counts = np.unique(fid_map[fid_map > 0], return_counts=True)
    crops = dict(zip(scene.fields.field_id, scene.fields.crop))
    planted = sorted(((n, i) for i, n in zip(ids, counts) if crops[i] in ("soybean", "corn", "sugarcane", "wheat")),
                     reverse=True)
    f_oats, f_b = int(planted[0][1]), int(planted[1][1])
    cfg_path = tmp_path / "r" / "region.yaml"
    cfg = yaml.safe_load(cfg_path.read_text())
    cfg.update({"crops": {"oats": OATS},
                "templates": [{"name": "oats", **_window(fid_map, f_oats)},
                              {"name": "patch_b", "crop": "corn", **_window(fid_map, f_b)}],
                "template_subset": ["oats", "patch_b", "harvested", "bare_soil"]})
    cfg_path.write_text(yaml.safe_dump(cfg))

    catalog = RegionCatalog(region_configs=[str(cfg_path)])
    (key,) = catalog.tile_keys()
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, [key])
    art = tmp_path / "art"
    stand_ins = {"grass_layer": grass_layer, "tree_points": tree_points, "tile_roads": tile_roads}
    res = materialize(
        [imagery_tile, elevation_tile, layer_masks, field_polygons, field_subcategories, tile_fields, orientation_map,
         strands,
         vitality_map, crop_instances, terrain_mesh, tile_scene] + [stand_ins[k] for k in AVAILABLE_INPUTS if k in stand_ins],
        partition_key=key, instance=instance,
        resources={"regions": catalog, "io_manager": FarmArtifactIOManager(root=str(art))},
    )
    assert res.success

    subs = read_geoparquet(art / "field_subcategories" / f"{key}.parquet").set_index("field_id")
    assert (subs.loc[f_oats, "subcategory"], subs.loc[f_oats, "crop"]) == ("oats", "oats")
    assert (subs.loc[f_b, "subcategory"], subs.loc[f_b, "crop"]) == ("patch_b", "corn")
    assert field_crops(subs.reset_index())[f_b] == "corn"

    table = load_crop_table(overrides={"oats": OATS})
    from farm_pipeline.fields.dense import strand_spacing
    from farm_pipeline.fields.layout import FieldPLMParams

    st = read_geoparquet(art / "strands" / f"{key}.parquet")
    dense_b = st[(st["field_id"] == f_b) & (st["kind"] == "dense")]
    spacing_px, k = strand_spacing(table["corn"].row_spacing_m, 1.0, FieldPLMParams().min_strand_px)
    assert len(dense_b) and np.allclose(dense_b["spacing_m"], spacing_px * 1.0)
    assert (dense_b["rows_per_strand"] == k).all()

    vit = read_geotiff(art / "vitality_map" / f"{key}.tif").band("vitality")
    for f in (f_oats, f_b):
        assert np.isfinite(vit[fid_map == f]).mean() > 0.9, f

    plants = read_geoparquet(art / "crop_instances" / f"{key}.parquet")
    pb = plants[plants["field_id"] == f_b]
    po = plants[plants["field_id"] == f_oats]
    assert len(pb) > 100 and set(pb["crop"]) == {"corn"} and set(pb["model"]) == {"corn_v1"}
    assert np.isfinite(pb["vitality"]).all()
    assert len(po) > 100 and set(po["crop"]) == {"oats"} and set(po["model"]) == {"wheat_v1"}
    assert set(po["stage"]) <= {1, 2} and np.isfinite(po["height_m"]).all()

    counts = res.asset_materializations_for_node("tile_scene")[0].metadata["instance_counts"].value
    n_oats = sum(v for k_, v in counts.items() if k_.startswith("oats_stage"))
    n_corn = sum(v for k_, v in counts.items() if k_.startswith("corn_stage"))
    assert n_oats == (plants["crop"] == "oats").sum() >= len(po)
    assert n_corn == (plants["crop"] == "corn").sum() >= len(pb)

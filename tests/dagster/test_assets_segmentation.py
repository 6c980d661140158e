"""materialize() of the segmentation assets (paper sec. 4) on one tile of a synthetic region."""

import numpy as np
import pytest
from dagster import DagsterInstance, materialize

from assets.ingest import imagery_tile
from assets.partitions import TILES
from assets.segmentation import field_polygons, layer_masks, region_labels, region_masks, tree_regions
from farm_pipeline.io.raster import read_geoparquet, read_geotiff
from resources import FarmArtifactIOManager, RegionCatalog
from resources.models import ModelWeights


@pytest.fixture(scope="module")
def synth_region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("synth_seg")
    write_synthetic_region(d, name="synth_s", seed=5, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    return d / "region.yaml"


def test_materialize_segmentation_assets(synth_region, tmp_path):
    catalog = RegionCatalog(region_configs=[str(synth_region)])
    keys = catalog.tile_keys()
    key = keys[0]
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, keys)
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    res = materialize(
        [imagery_tile, region_masks, region_labels, layer_masks, field_polygons, tree_regions],
        partition_key=key, instance=instance,
        resources={"regions": catalog, "io_manager": io, "models": ModelWeights()},
    )
    assert res.success
    for node in ("region_masks", "region_labels", "layer_masks", "field_polygons"):
        md = res.asset_materializations_for_node(node)[0].metadata
        assert "data:image/jpeg;base64" in md["preview"].value, node
    md = res.asset_materializations_for_node("region_masks")[0].metadata
    assert md["proposer"].value.startswith("field network") and md["n_regions"].value > 3

    masks = read_geotiff(tmp_path / "art" / "region_masks" / f"{key}.tif")
    lay = read_geotiff(tmp_path / "art" / "layer_masks" / f"{key}.tif")
    img = read_geotiff(tmp_path / "art" / "imagery_tile" / f"{key}.tif")
    assert masks.transform == img.transform == lay.transform and lay.crs.to_epsg() == 32615
    assert lay.band_names == ("class", "field_id", "tree_region_id", "water_id", "building_id")
    labels = masks.band("region_id")
    assert labels.min() >= 1  # whole tile valid -> every pixel in a region
    cls = lay.band("class")
    assert set(np.unique(cls)) <= {0, 1, 2, 3}
    # no farmstead in this synthetic scene: no built-up class, no building ids (issue 21 item 5)
    assert not (cls == 4).any() and not lay.band("building_id").any()
    # a dry synthetic scene (no water in its truth; the image has a NIR band: NDWI) has no water
    assert not (cls == 3).any() and not lay.band("water_id").any()
    assert res.asset_materializations_for_node("layer_masks")[0].metadata["water_method"].value == "ndwi"
    assert ((lay.band("field_id") > 0) == (cls == 1)).all()
    assert ((lay.band("tree_region_id") > 0) == (cls == 2)).all()

    # against the synthetic truth: most field pixels are found
    from farm_pipeline.synth import farm as synth
    import rasterio

    with rasterio.open(synth_region.parent / "truth" / "class_map.tif") as src:
        win = rasterio.windows.from_bounds(*masks.bounds, transform=src.transform)
        truth = src.read(1, window=win.round_offsets().round_lengths())
    truth = truth[: cls.shape[0], : cls.shape[1]]
    f_t, f_p = truth == synth.CLASS_FIELD, cls == 1
    iou = (f_t & f_p).sum() / max((f_t | f_p).sum(), 1)
    assert iou > max(0.7, f_t.mean())  # better than calling everything field

    fields = read_geoparquet(tmp_path / "art" / "field_polygons" / f"{key}.parquet")
    trees = read_geoparquet(tmp_path / "art" / "tree_regions" / f"{key}.parquet")
    assert fields.crs.to_epsg() == 32615 and len(fields) > 0
    assert {"field_id", "area_m2", "geometry"} <= set(fields.columns)
    x0, y0, x1, y1 = catalog.tile(key)[1].core_bounds
    rp = fields.geometry.representative_point()
    assert ((rp.x >= x0) & (rp.x < x1) & (rp.y >= y0) & (rp.y < y1)).all()
    assert set(trees["kind"]) <= {"clustered", "linear"}
    labels_df = read_geoparquet(tmp_path / "art" / "region_labels" / f"{key}.parquet")
    assert set(labels_df["region_id"]) == set(np.unique(labels).tolist())


def test_missing_sam_checkpoint_fails_with_clear_message(synth_region, tmp_path):
    catalog = RegionCatalog(region_configs=[str(synth_region)])
    key = catalog.tile_keys()[0]
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, [key])
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    res = materialize(
        [imagery_tile, region_masks], partition_key=key, instance=instance, raise_on_error=False,
        resources={"regions": catalog, "io_manager": io,
                   "models": ModelWeights(sam_checkpoint=str(tmp_path / "nope.pth"))},
    )
    assert not res.success
    failures = [e for e in res.all_events if e.is_step_failure]
    err = failures[0].step_failure_data.error
    msg = ""
    while err is not None:
        msg += err.message
        err = err.cause
    assert "nope.pth" in msg and "does not exist" in msg


def _materialize_masks(synth_region, tmp_path, models):
    catalog = RegionCatalog(region_configs=[str(synth_region)])
    key = catalog.tile_keys()[0]
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, [key])
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    res = materialize([imagery_tile, region_masks, region_labels], partition_key=key, instance=instance,
                      raise_on_error=False, resources={"regions": catalog, "io_manager": io, "models": models})
    return res, key


def test_pixel_size_outside_the_field_networks_range_falls_back_with_a_warning(synth_region, tmp_path,
                                                                               monkeypatch, caplog):
    import logging

    from farm_pipeline.segmentation import fieldnet

    monkeypatch.setattr(fieldnet, "TRAINED_PIXEL_RANGE", (0.3, 0.9))  # the 1 m region is now "outside"
    with caplog.at_level(logging.WARNING, logger="assets.segmentation"):
        res, key = _materialize_masks(synth_region, tmp_path, ModelWeights())
    assert res.success
    md = res.asset_materializations_for_node("region_masks")[0].metadata
    assert md["proposer"].value.startswith("classical (pixel size 1 m outside")
    assert any("outside the field network" in r.getMessage() for r in caplog.records), "the fallback is logged"
    masks = read_geotiff(tmp_path / "art" / "region_masks" / f"{key}.tif")
    assert masks.band_names == ("region_id",)  # no field_prob band: the classifier decides


def test_field_model_probability_decides_field_regions(synth_region, tmp_path):
    res, key = _materialize_masks(synth_region, tmp_path, ModelWeights())
    assert res.success
    masks = read_geotiff(tmp_path / "art" / "region_masks" / f"{key}.tif")
    assert masks.band_names == ("region_id", "field_prob")
    labels_df = read_geoparquet(tmp_path / "art" / "region_labels" / f"{key}.parquet")
    lab, prob = masks.band("region_id"), masks.band("field_prob")
    mean = np.bincount(lab.ravel(), prob.ravel().astype(float)) / np.maximum(np.bincount(lab.ravel()), 1)
    is_field = labels_df["label"].eq("field").to_numpy()
    np.testing.assert_array_equal(is_field, mean[labels_df["region_id"].to_numpy()] / 255.0 >= 0.5)


@pytest.mark.parametrize("problem", ["missing", "truncated"])
def test_broken_field_model_file_is_a_one_line_error_before_any_run(tmp_path, monkeypatch, capsys, problem):
    from farm_pipeline.segmentation import fieldnet
    from farm_pipeline.synth.farm import write_synthetic_region

    bad = tmp_path / "field_net.pt"
    if problem == "truncated":
        bad.write_bytes(fieldnet.DEFAULT_MODEL_PATH.read_bytes()[:5000])
    write_synthetic_region(tmp_path / "r", name="badmodel", seed=3, size_m=128, pixel_size=1.0, tile_size_m=128,
                           halo_m=16)
    monkeypatch.setenv("DAGSTER_HOME", str(tmp_path / "home"))
    monkeypatch.setenv("FARM_ARTIFACT_ROOT", str(tmp_path / "art"))
    (tmp_path / "home").mkdir()
    import subprocess
    import sys

    env = {**__import__("os").environ, "FARM_FIELD_MODEL": str(bad)}
    p = subprocess.run([sys.executable, "-m", "assets.run_region", str(tmp_path / "r" / "region.yaml")],
                       capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 2, p.stderr[-2000:]
    err = p.stderr.strip().splitlines()[-1]
    assert str(bad) in err and ("not found" in err or "truncated" in err)
    assert "Traceback" not in p.stderr
    assert not (tmp_path / "art" / "region_masks").exists()  # nothing ran

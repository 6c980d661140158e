"""materialize() of fidelity_metrics and fidelity_summary with stand-in upstream assets.

The upstream ``topdown_render`` and ``layer_masks`` are replaced by small test assets of the
same names (a render = the imagery with a known perturbation in the core; layers = the
synthetic truth), so the test checks the evaluation wiring and numbers, not other stages.
"""

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from dagster import DagsterInstance, asset, materialize

from assets.evaluation import fidelity_metrics, fidelity_summary
from assets.ingest import imagery_tile
from assets.partitions import TILES, tiles_partitions
from farm_pipeline.core.geo import GeoRaster
from resources import FarmArtifactIOManager, RegionCatalog


@pytest.fixture(scope="module")
def synth_region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("synth_eval")
    write_synthetic_region(d, name="synth_e", seed=5, size_m=384, pixel_size=1.0, tile_size_m=192, halo_m=16)
    return d


@asset(partitions_def=tiles_partitions)
def layer_masks(imagery_tile: GeoRaster) -> GeoRaster:
    import rasterio
    from rasterio.windows import from_bounds

    import tests.dagster.test_assets_evaluation as me

    with rasterio.open(me._FIELD_TIF) as src:
        w = from_bounds(*imagery_tile.bounds, transform=src.transform)
        fid = src.read(1, window=w, boundless=True, fill_value=0).astype(np.int32)
    z = np.zeros_like(fid)
    return GeoRaster(np.stack([(fid > 0).astype(np.int32), fid, z]), imagery_tile.transform, imagery_tile.crs,
                     band_names=("class", "field_id", "tree_region_id"), valid=imagery_tile.valid)


@asset(partitions_def=tiles_partitions)
def topdown_render(imagery_tile: GeoRaster) -> GeoRaster:
    d = imagery_tile.data[:3].copy()
    d[:, 40:60, 40:60] = 0  # a known error inside the core
    d[:, :8, :] = 255  # top rows: tile (0, 0) has no halo above, so these are core rows too
    return GeoRaster(d, imagery_tile.transform, imagery_tile.crs, band_names=("red", "green", "blue"))


_FIELD_TIF = None


def test_fidelity_metrics_and_summary(synth_region, tmp_path, monkeypatch):
    import tests.dagster.test_assets_evaluation as me

    for k in ("FARM_LPIPS_BACKBONE", "FARM_LPIPS_LINEAR"):
        monkeypatch.delenv(k, raising=False)
    monkeypatch.setattr(me, "_FIELD_TIF", str(synth_region / "truth" / "field_id.tif"))
    catalog = RegionCatalog(region_configs=[str(synth_region / "region.yaml")])
    keys = catalog.tile_keys()
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, keys)
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    res = materialize([imagery_tile, layer_masks, topdown_render, fidelity_metrics], partition_key=keys[0],
                      instance=instance, resources={"regions": catalog, "io_manager": io})
    assert res.success
    m = json.loads((tmp_path / "art" / "fidelity_metrics" / f"{keys[0]}.json").read_text())
    # expected PSNR from the same perturbation applied to the core of the image
    from farm_pipeline.io.raster import read_geotiff

    img = read_geotiff(tmp_path / "art" / "imagery_tile" / f"{keys[0]}.tif")
    _, tile = catalog.tile(keys[0])
    core = tile.core_in_halo
    a = img.rgb()
    b = a.copy()
    b[40:60, 40:60] = 0
    b[:8, :] = 255
    d = (a[core].astype(float) - b[core].astype(float))
    expect = 10 * math.log10(255 ** 2 / np.mean(d * d))
    assert m["psnr"] == pytest.approx(expect, abs=1e-6)
    assert m["core_shape"] == [192, 192] and m["ms_ssim"] is not None and 0 < m["ms_ssim"] < 1
    assert m["lpips"] is None and any("LPIPS" in n for n in m["notes"])
    assert m["row_fields_evaluated"] >= 1 and m["row_direction_agreement"] is not None
    md = res.asset_materializations_for_node("fidelity_metrics")[0].metadata
    assert "data:image/jpeg;base64" in md["preview"].value

    res2 = materialize([fidelity_summary], instance=instance, resources={"io_manager": io})
    assert res2.success
    s = json.loads((tmp_path / "art" / "fidelity_summary" / "fidelity_summary.json").read_text())
    assert s["tiles"] == 1 and s["tiles_without_metrics"] == len(keys) - 1
    assert s["psnr"]["mean"] == pytest.approx(expect, abs=1e-6)
    assert s["by_region"]["synth_e"]["tiles"] == 1


def test_evaluation_is_off_the_tile_job_and_has_its_own_job():
    """A production tile run (farm_tile_job) does not render or score anything for evaluation;
    farm_eval_job materialises the tile-partitioned evaluation assets (fidelity_metrics)."""
    from dagster import AssetKey

    from assets.definitions import EVAL_ASSET_KEYS, TILE_ASSET_KEYS, defs
    from assets.registry import EVAL_JOB_NAME, TILE_JOB_NAME

    tile = defs.resolve_job_def(TILE_JOB_NAME)
    ev = defs.resolve_job_def(EVAL_JOB_NAME)
    tile_nodes = {n.name for n in tile.graph.node_defs}
    eval_nodes = {n.name for n in ev.graph.node_defs}
    assert AssetKey("fidelity_metrics") not in set(TILE_ASSET_KEYS)
    assert "fidelity_metrics" not in tile_nodes and "topdown_render" in tile_nodes
    assert EVAL_ASSET_KEYS == [AssetKey("fidelity_metrics")]
    assert eval_nodes == {"fidelity_metrics"}
    assert ev.partitions_def is not None and ev.partitions_def.name == TILES


def test_run_region_evaluates_only_when_asked(tmp_path, monkeypatch, capsys):
    """``python -m assets.run_region`` leaves fidelity_metrics out; ``--evaluate-every 2`` scores
    every second tile and rebuilds fidelity_summary over those."""
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path / "r"
    write_synthetic_region(d, name="evr", seed=3, size_m=192, pixel_size=1.0, tile_size_m=96, halo_m=12)
    monkeypatch.setenv("DAGSTER_HOME", str(tmp_path / "home"))
    monkeypatch.setenv("FARM_ARTIFACT_ROOT", str(tmp_path / "art"))
    monkeypatch.setenv("FARM_CACHE_DIR", str(tmp_path / "cache"))
    (tmp_path / "home").mkdir()
    repo = Path(__file__).resolve().parents[2]
    env = {**os.environ, "PYTHONPATH": str(repo)}
    r = subprocess.run([sys.executable, "-m", "assets.run_region", str(d / "region.yaml"), "--tiles",
                        "evr__c000_r000"], cwd=repo, env=env, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert (tmp_path / "art" / "tile_scene" / "evr__c000_r000" / "index.json").is_file()
    assert not (tmp_path / "art" / "fidelity_metrics").exists()
    # the region-level assets are built after the tiles (fidelity_summary only when evaluated)
    # the region assets the tiles read back (their cuts tile_fields / tile_roads) between the two phases
    assert "region assets: region_fields (missing), region_road_graph (missing): ok" in r.stdout, r.stdout[-2000:]
    assert "region assets: region_render (missing), region_tileset (missing): ok" in r.stdout, r.stdout[-2000:]
    assert (tmp_path / "art" / "region_tileset" / "region_tileset.json").is_file()
    assert (tmp_path / "art" / "region_render" / "evr.vrt").is_file()
    r = subprocess.run([sys.executable, "-m", "assets.run_region", str(d / "region.yaml"), "--tiles",
                        "evr__c000_r000", "evr__c001_r000", "--evaluate-every", "2"],
                       cwd=repo, env=env, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    got = sorted(p.name for p in (tmp_path / "art" / "fidelity_metrics").iterdir())
    assert got == ["evr__c000_r000.json"]
    s = json.loads((tmp_path / "art" / "fidelity_summary" / "fidelity_summary.json").read_text())
    assert s["tiles_without_metrics"] == 3  # the region registers 4 tiles; only the first was scored
    # both tiles were (re-)materialised: every region asset is stale, the summary new
    assert ("region assets: fidelity_summary (missing), region_render (stale), region_tileset (stale): ok"
            in r.stdout), r.stdout[-2000:]

"""materialize() of the ingestion assets for two partitions of a synthetic region."""

import numpy as np
import pytest
from dagster import DagsterInstance, materialize

from assets.ingest import elevation_tile, imagery_tile
from assets.partitions import TILES
from farm_pipeline.io.raster import read_geotiff
from resources import FarmArtifactIOManager, RegionCatalog


@pytest.fixture(scope="module")
def synth_region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("synth")
    write_synthetic_region(d, name="synth_t", seed=3, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    return d / "region.yaml"


def test_materialize_ingestion_two_partitions(synth_region, tmp_path):
    catalog = RegionCatalog(region_configs=[str(synth_region)])
    keys = catalog.tile_keys()
    assert keys == ["synth_t__c000_r000", "synth_t__c001_r000", "synth_t__c000_r001", "synth_t__c001_r001"]
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, keys)
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    for key in keys[:2]:
        res = materialize([imagery_tile, elevation_tile], partition_key=key, instance=instance,
                          resources={"regions": catalog, "io_manager": io})
        assert res.success
        mats = res.asset_materializations_for_node("imagery_tile")
        md = mats[0].metadata
        assert md["tile"].value == key and "data:image/jpeg;base64" in md["preview"].value
        assert md["bands"].value == ["red", "green", "blue", "nir"]
    img = read_geotiff(tmp_path / "art" / "imagery_tile" / f"{keys[1]}.tif")
    dem = read_geotiff(tmp_path / "art" / "elevation_tile" / f"{keys[1]}.tif")
    # tile (1, 0): 128 px core + 16 px halo on the left only (right and top clip at the region edge)
    assert img.data.shape == (4, 144, 144) and dem.data.shape == (1, 144, 144)
    assert img.transform == dem.transform and img.crs == dem.crs
    assert img.crs.to_epsg() == 32615
    assert np.isfinite(dem.data).all() and dem.data.std() > 0  # the synthetic DEM is not flat
    _, tile = catalog.tile(keys[1])
    assert img.transform == tile.halo_transform
    # the materialisations are recorded against the instance per partition
    from dagster import AssetKey

    recorded = instance.get_materialized_partitions(AssetKey("imagery_tile"))
    assert recorded == set(keys[:2])


def test_unknown_region_tile_fails_cleanly(synth_region, tmp_path):
    catalog = RegionCatalog(region_configs=[str(synth_region)])
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, ["other__c000_r000"])
    res = materialize([imagery_tile], partition_key="other__c000_r000", instance=instance, raise_on_error=False,
                      resources={"regions": catalog, "io_manager": FarmArtifactIOManager(root=str(tmp_path))})
    assert not res.success
    assert not (tmp_path / "imagery_tile").exists() or not list((tmp_path / "imagery_tile").iterdir())


def test_definitions_load_and_job_selects_tile_assets():
    from assets.definitions import TILE_ASSET_KEYS, defs

    job = defs.resolve_job_def("farm_tile_job")
    names = {k.to_user_string() for k in TILE_ASSET_KEYS}
    assert {"imagery_tile", "elevation_tile"} <= names
    assert job.partitions_def is not None and job.partitions_def.name == TILES

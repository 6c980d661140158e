"""Tile registration: the job and the sensor that read region configs."""

import numpy as np
from dagster import DagsterInstance, build_sensor_context, materialize

from assets.ingest import imagery_tile
from assets.partitions import TILES
from assets.registry import region_tiles_sensor, register_tiles_job
from resources import FarmArtifactIOManager, RegionCatalog

from .conftest import write_region, write_tif


def _two_regions(tmp_path):
    a = tmp_path / "a"
    b = tmp_path / "b"
    a.mkdir()
    b.mkdir()
    write_tif(a / "image.tif", np.full((3, 100, 100), 90, np.uint8))
    write_tif(b / "image.tif", np.full((3, 60, 130), 120, np.uint8))
    return [str(write_region(a, name="alpha", tile_size_m=50, halo_m=5)),
            str(write_region(b, name="beta", tile_size_m=64, halo_m=8))]


def test_register_job_adds_partitions_of_two_regions(tmp_path):
    cfgs = _two_regions(tmp_path)
    instance = DagsterInstance.ephemeral()
    res = register_tiles_job.execute_in_process(instance=instance,
                                                resources={"regions": RegionCatalog(region_configs=cfgs)})
    assert res.success
    keys = set(instance.get_dynamic_partitions(TILES))
    assert keys == {"alpha__c000_r000", "alpha__c001_r000", "alpha__c000_r001", "alpha__c001_r001",
                    "beta__c000_r000", "beta__c001_r000", "beta__c002_r000"}


def test_sensor_registers_and_requests_runs_on_change(tmp_path):
    cfgs = _two_regions(tmp_path)
    catalog = RegionCatalog(region_configs=cfgs)
    instance = DagsterInstance.ephemeral()
    ctx = build_sensor_context(instance=instance, resources={"regions": catalog})
    r1 = region_tiles_sensor(ctx)
    assert len(r1.run_requests) == 7
    assert set(r1.dynamic_partitions_requests[0].partition_keys) >= {"alpha__c000_r000", "beta__c002_r000"}
    ctx2 = build_sensor_context(instance=instance, resources={"regions": catalog}, cursor=r1.cursor)
    r2 = region_tiles_sensor(ctx2)
    assert not r2.run_requests
    # touch beta's imagery: only beta's tiles are requested again
    import os
    import time

    p = tmp_path / "b" / "image.tif"
    os.utime(p, (time.time() + 5, time.time() + 5))
    ctx3 = build_sensor_context(instance=instance, resources={"regions": catalog}, cursor=r1.cursor)
    r3 = region_tiles_sensor(ctx3)
    assert sorted(rr.partition_key for rr in r3.run_requests) == ["beta__c000_r000", "beta__c001_r000", "beta__c002_r000"]


def test_all_nodata_tile_writes_no_artifact(tmp_path):
    d = np.full((3, 100, 100), 80, np.uint8)
    d[:, :, :60] = 0
    write_tif(tmp_path / "image.tif", d, nodata=0)
    cat = RegionCatalog(region_configs=[str(write_region(tmp_path, name="holes", tile_size_m=40, halo_m=4))])
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, cat.tile_keys())
    root = tmp_path / "art"
    res = materialize([imagery_tile], partition_key="holes__c000_r000", instance=instance, raise_on_error=False,
                      resources={"regions": cat, "io_manager": FarmArtifactIOManager(root=str(root))})
    assert not res.success
    failure = " ".join(str(e.event_specific_data) for e in res.all_events if e.is_failure)
    assert "image.tif" in failure and "no valid pixels" in failure
    assert not (root / "imagery_tile").exists() or not list((root / "imagery_tile").iterdir())
    ok = materialize([imagery_tile], partition_key="holes__c002_r000", instance=instance,
                     resources={"regions": cat, "io_manager": FarmArtifactIOManager(root=str(root))})
    assert ok.success

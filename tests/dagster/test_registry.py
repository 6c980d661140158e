"""Tile registration: the job and the sensor that read region configs."""

import numpy as np
from dagster import DagsterInstance, build_sensor_context, materialize

from assets.ingest import imagery_tile
from assets.partitions import TILES
from assets.registry import region_tiles_sensor, register_tiles_job
from resources import FarmArtifactIOManager, RegionCatalog

from tests.conftest import write_region, write_tif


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


_RACE = r"""
import sys, time
from assets.registry import open_instance, register_keys
from assets.partitions import TILES
n, start_at, mode = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
keys = [f"race__c{c:03d}_r{r:03d}" for r in range(100) for c in range(n // 100)]
while time.time() < start_at:
    time.sleep(0.005)
if mode == "plain":  # what run_region did before: DagsterInstance.get() and one add of every new key
    from dagster import DagsterInstance
    inst = DagsterInstance.get()
    have = set(inst.get_dynamic_partitions(TILES))
    inst.add_dynamic_partitions(TILES, [k for k in keys if k not in have])
else:
    register_keys(open_instance(), keys)
"""


def _race(tmp_path, mode, n=5000):
    import os
    import subprocess
    import sys
    import time
    from pathlib import Path

    repo = Path(__file__).resolve().parents[2]
    home = tmp_path / f"home_{mode}"
    home.mkdir()  # brand new, empty DAGSTER_HOME: both processes create the schema
    env = {**os.environ, "DAGSTER_HOME": str(home), "PYTHONPATH": str(repo)}
    start_at = time.time() + 12  # both have imported dagster by then
    procs = [subprocess.Popen([sys.executable, "-c", _RACE, str(n), str(start_at), mode], cwd=repo, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _ in range(2)]
    outs = [p.communicate(timeout=300) for p in procs]
    return [p.returncode for p in procs], outs, home


def test_two_processes_register_the_same_new_keys_on_a_new_instance(tmp_path):
    rcs, outs, home = _race(tmp_path, "farm")
    assert rcs == [0, 0], [o[1][-2000:] for o in outs]
    import sqlite3

    con = sqlite3.connect(home / "history" / "runs" / "index.db")
    rows = con.execute("select partition from dynamic_partitions where partitions_def_name = ?", (TILES,)).fetchall()
    assert len(rows) == 5000 and len({r[0] for r in rows}) == 5000


def test_register_in_chunks_only_adds_missing_keys():
    from assets.registry import register_keys

    calls = []
    instance = DagsterInstance.ephemeral()
    orig = instance.add_dynamic_partitions
    instance.add_dynamic_partitions = lambda name, keys: (calls.append(len(keys)), orig(name, keys))
    keys = [f"big__c{c:03d}_r000" for c in range(2500)]
    assert register_keys(instance, keys[:10]) == 10
    assert register_keys(instance, keys) == 2490
    assert calls == [10, 1000, 1000, 490]
    assert register_keys(instance, keys) == 0 and calls == [10, 1000, 1000, 490]
    assert sorted(instance.get_dynamic_partitions(TILES)) == sorted(keys)

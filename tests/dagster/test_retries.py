"""Transient artifact-store failures are retried; permanent ones fail only their tile."""

import re

import numpy as np
import pytest
from dagster import AssetSelection, DagsterInstance, Definitions, define_asset_job
from fsspec.implementations.memory import MemoryFileSystem
import fsspec

from assets.definitions import TILE_RETRY_POLICY
from assets.ingest import elevation_tile, imagery_tile
from assets.partitions import TILES, tiles_partitions
from resources import FarmArtifactIOManager, RegionCatalog

from tests.conftest import write_region, write_tif


class FlakyFS(MemoryFileSystem):
    """An in-memory store whose uploads fail: once per path (transient) or always (permanent) for marked paths."""

    protocol = ("flaky",)
    root_marker = "/"
    attempts: dict = {}
    permanent: set = set()
    store = {}
    pseudo_dirs = [""]

    @classmethod
    def _strip_protocol(cls, path):
        path = str(path)
        if path.startswith("flaky://"):
            path = path[len("flaky://"):]
        return "/" + path.lstrip("/")

    def put_file(self, lpath, rpath, *args, **kwargs):
        # every upload goes to a temporary name unique to the writer (".<name>.<host>.<pid>.<random>.tmp"):
        # count the attempts per final artifact
        key = re.sub(r"/\.([^/]+?)\.[A-Za-z0-9-]+\.\d+\.[0-9a-f]{12}\.tmp$", r"/\1", rpath)
        n = FlakyFS.attempts.get(key, 0)
        FlakyFS.attempts[key] = n + 1
        if any(p in rpath for p in FlakyFS.permanent):
            raise OSError(f"store unavailable for {rpath}")
        if n == 0:
            raise ConnectionError(f"transient: connection reset writing {rpath}")
        return super().put_file(lpath, rpath, *args, **kwargs)


@pytest.fixture
def flaky_root():
    fsspec.register_implementation("flaky", FlakyFS, clobber=True)
    FlakyFS.attempts.clear()
    FlakyFS.permanent.clear()
    FlakyFS.store.clear()
    import warnings

    warnings.filterwarnings("ignore", message=".*flaky.*filesystem not explicitly implemented")
    yield "flaky://artifacts"


def _setup(tmp_path, root):
    write_tif(tmp_path / "image.tif", np.full((3, 100, 100), 90, np.uint8))
    cat = RegionCatalog(region_configs=[str(write_region(tmp_path, name="alpha", tile_size_m=50, halo_m=5))])
    job = define_asset_job("tile_job", selection=AssetSelection.assets(imagery_tile, elevation_tile),
                           partitions_def=tiles_partitions, op_retry_policy=TILE_RETRY_POLICY)
    defs = Definitions(assets=[imagery_tile, elevation_tile], jobs=[job],
                       resources={"regions": cat, "io_manager": FarmArtifactIOManager(root=root)})
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions(TILES, cat.tile_keys())
    return defs.resolve_job_def("tile_job"), inst


def test_transient_failure_retried(tmp_path, flaky_root):
    job, inst = _setup(tmp_path, flaky_root)
    res = job.execute_in_process(partition_key="alpha__c000_r000", instance=inst, raise_on_error=False)
    assert res.success
    # each artifact needed a second attempt, and both files are there
    tifs = [p for p in FlakyFS.attempts if p.endswith(".tif.tmp") or p.endswith(".tif")]
    assert tifs and all(FlakyFS.attempts[p] == 2 for p in tifs)
    fs = FlakyFS()
    assert fs.exists("/artifacts/imagery_tile/alpha__c000_r000.tif")
    assert fs.exists("/artifacts/elevation_tile/alpha__c000_r000.tif")
    retries = [e for e in res.all_events if e.event_type_value == "STEP_UP_FOR_RETRY"]
    assert len(retries) == 2


def test_permanent_failure_fails_only_its_tile(tmp_path, flaky_root):
    job, inst = _setup(tmp_path, flaky_root)
    FlakyFS.permanent.add("alpha__c001_r000")
    bad = job.execute_in_process(partition_key="alpha__c001_r000", instance=inst, raise_on_error=False)
    good = job.execute_in_process(partition_key="alpha__c000_r001", instance=inst, raise_on_error=False)
    assert not bad.success and good.success
    fs = FlakyFS()
    assert not fs.exists("/artifacts/imagery_tile/alpha__c001_r000.tif")
    assert fs.exists("/artifacts/imagery_tile/alpha__c000_r001.tif")
    # 1 try + 2 retries for each failing step
    assert max(FlakyFS.attempts[p] for p in FlakyFS.attempts if "alpha__c001_r000" in p) == 3


def _nodata_region(tmp_path):
    d = np.full((3, 100, 100), 80, np.uint8)
    d[:, :, :60] = 0  # tile c000_r000 (50 m of 1 m pixels) holds only nodata
    write_tif(tmp_path / "image.tif", d, nodata=0)
    return write_region(tmp_path, name="holes", tile_size_m=50, halo_m=5)


def test_input_error_is_not_retried_and_summarised_in_one_line(tmp_path):
    from assets.run_region import failure_summary

    cat = RegionCatalog(region_configs=[str(_nodata_region(tmp_path))])
    job = define_asset_job("tile_job", selection=AssetSelection.assets(imagery_tile, elevation_tile),
                           partitions_def=tiles_partitions, op_retry_policy=TILE_RETRY_POLICY)
    defs = Definitions(assets=[imagery_tile, elevation_tile], jobs=[job],
                       resources={"regions": cat, "io_manager": FarmArtifactIOManager(root=str(tmp_path / "art"))})
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions(TILES, cat.tile_keys())
    res = defs.resolve_job_def("tile_job").execute_in_process(partition_key="holes__c000_r000", instance=inst,
                                                              raise_on_error=False)
    assert not res.success
    assert not [e for e in res.all_events if e.event_type_value == "STEP_UP_FOR_RETRY"]
    (fail,) = [e for e in res.all_events if e.is_step_failure]
    assert fail.step_key == "imagery_tile"
    summary = failure_summary(res)
    assert "\n" not in summary and summary.startswith("imagery_tile: InputError: ")
    assert str(tmp_path / "image.tif") in summary and "holds no valid pixels" in summary
    assert res.is_node_success("elevation_tile")


def test_run_region_prints_the_input_error_without_retries(tmp_path):
    import os
    import subprocess
    import sys
    from pathlib import Path

    repo = Path(__file__).resolve().parents[2]
    cfg = _nodata_region(tmp_path)
    home = tmp_path / "dh"
    env = {**os.environ, "DAGSTER_HOME": str(home), "FARM_ARTIFACT_ROOT": str(tmp_path / "art"),
           "PYTHONPATH": str(repo)}
    r = subprocess.run([sys.executable, "-m", "assets.run_region", str(cfg), "--tiles", "holes__c000_r000"],
                       cwd=repo, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 1, r.stderr[-3000:]
    (line,) = [ln for ln in r.stdout.splitlines() if "FAILED" in ln]
    assert "imagery_tile: InputError: " in line and str(tmp_path / "image.tif") in line
    assert "holds no valid pixels" in line
    from dagster import DagsterEventType, EventRecordsFilter

    with DagsterInstance.from_config(str(home)) as inst:
        assert not inst.get_event_records(EventRecordsFilter(event_type=DagsterEventType.STEP_UP_FOR_RETRY))
        assert inst.get_event_records(EventRecordsFilter(event_type=DagsterEventType.STEP_FAILURE))

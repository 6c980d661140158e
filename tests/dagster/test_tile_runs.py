"""``python -m assets.run_region`` runs each tile's steps in one process, two tiles at once (issue 19).

What the Dagster UI shows stays what the multiprocess executor recorded: SUCCESS runs of
``farm_tile_job`` per tile (two: up to the field decisions, then the rest after ``region_fields``;
tagged with their worker's pid), a materialisation with a data version
of every product asset of every tile, and every asset check evaluated; the artifacts are the
same bytes as one tile after the other in one process.
"""

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
KEYS = ["par__c000_r000", "par__c001_r000"]


@pytest.fixture(scope="module")
def region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("par")
    write_synthetic_region(d / "r", name="par", seed=5, size_m=192, pixel_size=1.0, tile_size_m=96, halo_m=12)
    return d


def _run_region(region: Path, name: str, workers: int):
    home, art = region / f"home_{name}", region / f"art_{name}"
    home.mkdir()
    env = {**os.environ, "PYTHONPATH": str(REPO), "DAGSTER_HOME": str(home), "FARM_ARTIFACT_ROOT": str(art),
           "FARM_CACHE_DIR": str(region / f"cache_{name}")}
    r = subprocess.run([sys.executable, "-m", "assets.run_region", str(region / "r" / "region.yaml"), "--tiles",
                        *KEYS, "--workers", str(workers)], cwd=REPO, env=env, capture_output=True, text=True,
                       timeout=1800)  # a loaded 2-core machine
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    hashes = {str(p.relative_to(art)): hashlib.sha256(p.read_bytes()).hexdigest()
              for p in sorted(art.rglob("*")) if p.is_file() and not p.name.startswith(".")}
    return home, hashes, r.stdout


@pytest.fixture(scope="module")
def parallel(region):
    return _run_region(region, "two", 2)


def test_two_workers_record_runs_materialisations_data_versions_and_checks(parallel):
    from dagster import AssetKey, DagsterInstance, DagsterRunStatus, RunsFilter

    from assets.definitions import CHECKS, TILE_ASSET_KEYS
    from assets.registry import TILE_JOB_NAME
    from assets.run_monitor import PID_TAG

    home, _, out = parallel
    assert "2 at once" in out
    with DagsterInstance.from_config(str(home)) as inst:
        runs = inst.get_runs(RunsFilter(job_name=TILE_JOB_NAME))
        # two runs per tile: up to the field decisions, then (after region_fields) the rest
        assert sorted(r.tags["dagster/partition"] for r in runs) == sorted(KEYS * 2)
        assert all(r.status == DagsterRunStatus.SUCCESS for r in runs)
        phases = {}
        for r in runs:
            phases.setdefault(frozenset(r.asset_selection or ()), []).append(r)
        assert len(phases) == 2
        for group in phases.values():  # in each phase the two tiles ran in two worker processes
            assert sorted(r.tags["dagster/partition"] for r in group) == KEYS
            assert len({r.tags[PID_TAG] for r in group}) == 2
        assert inst.get_latest_materialization_event(AssetKey("region_fields")) is not None
        for key in TILE_ASSET_KEYS:
            for tile in KEYS:
                rec = inst.get_latest_data_version_record(key, partition_key=tile)
                assert rec is not None, (key, tile)
                assert rec.asset_materialization.tags.get("dagster/data_version"), (key, tile)
        check_keys = [k for c in CHECKS for k in c.check_keys if k.asset_key in TILE_ASSET_KEYS]
        assert check_keys
        for ck in check_keys:
            recs = inst.event_log_storage.get_asset_check_execution_history(ck, limit=10)
            # evaluated in the run (of each tile) that materialised its asset
            assert len({r.run_id for r in recs} & {r.run_id for r in runs}) == len(KEYS), ck
        assert AssetKey("tile_scene") in TILE_ASSET_KEYS


def test_two_workers_write_the_same_bytes_as_one_process(region, parallel):
    _, two, _ = parallel
    _, one, out = _run_region(region, "one", 1)
    assert "at once" not in out
    assert two.keys() == one.keys() and len(one) >= 2 * 15
    assert [k for k in one if one[k] != two[k]] == []

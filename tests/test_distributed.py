"""A real distributed run: every tile asset of farm_tile_job on a dask.distributed cluster of two
worker processes (dagster-dask), compared byte for byte with a local in-process run.

The job's steps are shipped to the dask workers, which rebuild the job from a reconstructable
pointer (``deploy.dask_executor.dask_tile_job``), write their events to the shared sqlite instance and their
artifacts to the shared artifact root.  Each event carries the pid of the process that made it:
the steps' STEP_START events must come from at least two distinct worker pids, none of them the
test process.
"""

import hashlib
import os
import time
from pathlib import Path

import pytest
from dagster import DagsterEventType, execute_job, instance_for_test, reconstructable

from deploy.dask_executor import dask_tile_job

REPO = Path(__file__).resolve().parents[1]


def _resources_config(region_yaml, root):
    return {"regions": {"config": {"region_configs": [str(region_yaml)]}},
            "io_manager": {"config": {"root": str(root)}}}


def _digest_tree(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def region(tmp_path_factory):
    from farm_pipeline.synth import write_synthetic_region

    d = tmp_path_factory.mktemp("dist_region")
    write_synthetic_region(d, name="dist", seed=11, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    return d / "region.yaml"


@pytest.fixture
def dask_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                                       dashboard_address=None, local_directory=str(tmp_path / "dask"),
                                       silence_logs=40, memory_limit="3GiB")
    try:
        yield cluster
    finally:
        pids = [w.process.pid for w in cluster.workers.values() if getattr(w, "process", None) and w.process.pid]
        cluster.close(timeout=20)
        for pid in pids:  # never leave a worker behind
            try:
                os.kill(pid, 9)
            except ProcessLookupError:
                pass


def test_dask_run_matches_local_run_byte_for_byte(region, tmp_path, dask_cluster):
    from resources import RegionCatalog

    keys = RegionCatalog(region_configs=[str(region)]).tile_keys()
    run_keys = [keys[0], keys[-1]]  # two tiles: a corner with and one without a left halo
    assert len(set(run_keys)) == 2
    workers = dask_cluster.scheduler_info["workers"]
    assert len(workers) == 2
    t0 = time.perf_counter()

    (tmp_path / "home").mkdir()
    with instance_for_test(temp_dir=str(tmp_path / "home")) as instance:
        instance.add_dynamic_partitions("tiles", keys)
        dist_root, local_root = tmp_path / "dist_art", tmp_path / "local_art"
        cfg = {"resources": _resources_config(region, dist_root),
               "execution": {"config": {"cluster": {"existing": {"address": dask_cluster.scheduler_address}}}},
               "loggers": {"console": {"config": {"log_level": "WARNING"}}}}
        step_pids: dict[str, int] = {}
        for key in run_keys:
            with execute_job(reconstructable(dask_tile_job), instance=instance, run_config=cfg,
                             tags={"dagster/partition": key}) as res:
                assert res.success, [e.message for e in res.all_events if e.is_failure]
                starts = instance.all_logs(res.run_id, of_type=DagsterEventType.STEP_START)
                for e in starts:
                    step_pids[f"{key}:{e.dagster_event.step_key}"] = e.dagster_event.pid
        t_dist = time.perf_counter() - t0

        # the same job, in process, on its own artifact root
        from assets.definitions import defs

        local_job = defs.resolve_job_def("farm_tile_job")
        for key in run_keys:
            r = local_job.execute_in_process(partition_key=key, instance=instance,
                                             run_config={"resources": _resources_config(region, local_root)})
            assert r.success

    n_steps = len(step_pids)
    from assets.definitions import TILE_ASSET_KEYS

    assert n_steps >= 2 * len(TILE_ASSET_KEYS) >= 4
    pids = set(step_pids.values())
    print(f"\n{n_steps} steps on worker pids {sorted(pids)}; distributed run {t_dist:.1f} s")
    assert os.getpid() not in pids
    assert len(pids) >= 2, f"all steps ran in one process: {step_pids}"
    worker_pids = {w.process.pid for w in dask_cluster.workers.values()}
    assert pids <= worker_pids

    dist, local = _digest_tree(dist_root), _digest_tree(local_root)
    # one artifact per asset and tile, the same names, the same bytes
    assert len(dist) >= 2 * len(TILE_ASSET_KEYS)
    assert sorted(dist) == sorted(local)
    differing = [k for k in dist if dist[k] != local[k]]
    assert not differing, f"distributed artifacts differ from the local run: {differing}"

"""The monthly rebuild schedule and the run-queue limits of the project-local instance."""

import datetime as dt
import shutil
from pathlib import Path

import numpy as np
import pytest
from dagster import DagsterInstance, DagsterRunStatus, SkipReason, build_schedule_context, instance_for_test

from assets.partitions import TILES
from assets.schedules import REBUILD_CRON, rebuild_requests, regional_rebuild_schedule
from assets.tile_batch import tiles_of_run_config
from resources import RegionCatalog

from tests.conftest import write_region, write_tif

REPO = Path(__file__).resolve().parents[2]


def _catalog(tmp_path):
    write_tif(tmp_path / "image.tif", np.full((3, 100, 100), 90, np.uint8))
    return RegionCatalog(region_configs=[str(write_region(tmp_path, name="alpha", tile_size_m=50, halo_m=5))])


def test_schedule_requests_batched_runs_of_the_registered_tiles(tmp_path):
    catalog = _catalog(tmp_path)
    with instance_for_test() as instance:
        _check_schedule(instance, catalog)


def _check_schedule(instance, catalog):
    keys = catalog.tile_keys()
    assert len(keys) == 4
    # a tile of a region that is no longer configured is left out
    instance.add_dynamic_partitions(TILES, keys + ["gone__c000_r000"])
    when = dt.datetime(2026, 12, 1, 2, 0, tzinfo=dt.timezone.utc)
    with build_schedule_context(instance=instance, scheduled_execution_time=when,
                                resources={"regions": catalog}) as ctx:
        reqs = list(regional_rebuild_schedule(ctx))
    # one farm_tile_batch_job run for the region's 4 tiles, split over its lanes
    assert len(reqs) == 1 and reqs[0].job_name == "farm_tile_batch_job" and reqs[0].partition_key is None
    assert tiles_of_run_config(reqs[0].run_config) == sorted(keys)
    assert reqs[0].run_config["ops"]["tile_lane_0"]["config"]["tiles"] == sorted(keys)[0::2]
    assert "2026-12" in reqs[0].run_key and reqs[0].tags["farm/tiles"] == "4"
    assert all(r.tags["farm/trigger"] == "regional_rebuild" and r.tags["farm/region"] == "alpha" for r in reqs)
    # next month: new run keys, the same tiles
    with build_schedule_context(instance=instance, scheduled_execution_time=when.replace(year=2027, month=1),
                                resources={"regions": catalog}) as ctx2:
        reqs2 = list(regional_rebuild_schedule(ctx2))
    assert {k for r in reqs2 for k in tiles_of_run_config(r.run_config)} == set(keys)
    assert not {r.run_key for r in reqs} & {r.run_key for r in reqs2}


def test_schedule_skips_without_tiles(tmp_path):
    with instance_for_test() as instance:
        with build_schedule_context(instance=instance, resources={"regions": _catalog(tmp_path)},
                                    scheduled_execution_time=dt.datetime(2026, 1, 1, tzinfo=dt.timezone.utc)) as ctx:
            res = regional_rebuild_schedule(ctx)
        assert isinstance(res, SkipReason) and "no tiles registered" in res.skip_message


def test_rebuild_requests_validates_and_orders():
    reqs, skipped = rebuild_requests(["b__c000_r000", "a__c001_r000", "a__c000_r000", "a__c000_r000"], {"a"}, "p")
    assert [tiles_of_run_config(r.run_config) for r in reqs] == [["a__c000_r000", "a__c001_r000"]]
    assert skipped == ["b__c000_r000"]
    with pytest.raises(ValueError):
        rebuild_requests(["a__c000_r000"], {"a"}, "")
    # at most `batch` tiles per run, one region per run, distinct run keys
    keys = [f"a__c{c:03d}_r000" for c in range(5)] + ["c__c000_r000"]
    reqs, _ = rebuild_requests(keys, {"a", "c"}, "p", batch=2)
    assert [tiles_of_run_config(r.run_config) for r in reqs] == [keys[0:2], keys[2:4], keys[4:5], keys[5:]]
    assert len({r.run_key for r in reqs}) == 4 and [r.tags["farm/region"] for r in reqs] == ["a", "a", "a", "c"]


def test_schedule_is_registered_monthly_against_the_tile_batch_job():
    from assets.definitions import defs

    sched = defs.get_schedule_def("regional_rebuild_schedule")
    assert sched.cron_schedule == REBUILD_CRON == "0 2 1 * *"
    assert sched.job_name == "farm_tile_batch_job"
    job = defs.resolve_job_def("farm_tile_job")
    assert job.partitions_def is not None and job.partitions_def.name == TILES


# ------------------------------------------------------------------ run queue limits
def _queued_instance(tmp_path):
    """An instance loaded from the project's dagster.yaml (copied into a temp DAGSTER_HOME)."""
    home = tmp_path / "home"
    home.mkdir()
    shutil.copy(REPO / "dagster_home" / "dagster.yaml", home / "dagster.yaml")
    return DagsterInstance.from_config(str(home))


def test_project_instance_config_limits_runs(tmp_path):
    from dagster._core.run_coordinator import QueuedRunCoordinator

    with _queued_instance(tmp_path) as instance:
        assert isinstance(instance.run_coordinator, QueuedRunCoordinator)
        rq = instance.get_concurrency_config().run_queue_config
        assert rq.max_concurrent_runs == 2
        limits = {(lim["key"], lim.get("value")): lim["limit"] for lim in rq.tag_concurrency_limits}
        assert limits[("dagster/backfill", None)] == 1
        assert limits[("farm/kind", "tile")] == 1
    # every run's executor runs at most 2 steps at once, so 1 backfill run = at most 2 busy cores
    from assets.definitions import defs

    assert defs.executor.name == "multiprocess"
    assert defs.executor.config_schema is not None


def test_queue_dequeues_one_backfill_run_at_a_time(tmp_path):
    """The run-queue daemon's own selection logic, on the project's config: of 5 queued backfill
    runs of tiles only one is dequeued; while it runs none is; other runs still go."""
    from dagster._core.test_utils import create_run_for_test
    from dagster._daemon.run_coordinator.queued_run_coordinator_daemon import QueuedRunCoordinatorDaemon

    from dagster._core.remote_origin import RegisteredCodeLocationOrigin, RemoteJobOrigin, RemoteRepositoryOrigin

    repo = RemoteRepositoryOrigin(RegisteredCodeLocationOrigin("farm-scene"), "__repository__")

    def queued(job_name, tags=None):
        return create_run_for_test(instance, job_name=job_name, status=DagsterRunStatus.QUEUED, tags=tags,
                                   remote_job_origin=RemoteJobOrigin(repo, job_name))

    with _queued_instance(tmp_path) as instance:
        backfill = [queued("__ASSET_JOB", {"dagster/backfill": "bf1", "dagster/partition": f"t{i}"})
                    for i in range(5)]
        other = queued("register_tiles_job")
        daemon = QueuedRunCoordinatorDaemon(interval_seconds=1)
        cfg = instance.get_concurrency_config()
        picked = daemon._get_runs_to_dequeue(instance, cfg, None)
        ids = {r.run_id for r in picked}
        assert len(ids & {r.run_id for r in backfill}) == 1
        assert other.run_id in ids and len(picked) == 2
        # mark the picked backfill run as started: no other backfill run may start
        first = next(r for r in picked if r.run_id != other.run_id)
        instance.run_storage.handle_run_event(first.run_id, _event(first, "PIPELINE_START"))
        instance.run_storage.handle_run_event(other.run_id, _event(other, "PIPELINE_SUCCESS"))
        picked2 = daemon._get_runs_to_dequeue(instance, cfg, None)
        assert picked2 == []
        # the backfill is over (the rest cancelled): both slots are free again, but tile runs of
        # farm_tile_job (schedule, sensor) still start one at a time
        instance.run_storage.handle_run_event(first.run_id, _event(first, "PIPELINE_SUCCESS"))
        for r in backfill:
            if r.run_id != first.run_id:
                instance.delete_run(r.run_id)
        tiles = [queued("farm_tile_job", {"farm/kind": "tile"}) for _ in range(3)]
        small = queued("register_tiles_job")
        picked3 = {r.run_id for r in daemon._get_runs_to_dequeue(instance, cfg, None)}
        assert len(picked3 & {r.run_id for r in tiles}) == 1 and small.run_id in picked3 and len(picked3) == 2


def _event(run, kind):
    from dagster._core.events import DagsterEvent, DagsterEventType

    return DagsterEvent(event_type_value=DagsterEventType[kind].value, job_name=run.job_name)

"""Schedules: the monthly regional rebuild of every registered tile.

The paper's scenes are rebuilt when new imagery of a region arrives; imagery programmes such as
NAIP publish on a calendar, so a monthly rebuild is the regular case (the ``region_tiles_sensor``
of ``assets/registry.py`` covers the irregular one: a region config or imagery file that changed).

``regional_rebuild_schedule`` requests runs of ``farm_tile_batch_job`` (assets/tile_batch.py: up
to ``REBUILD_BATCH`` tiles of one region per run, each tile's assets reported under its own
partition; far less orchestration and run history per tile than one run per tile) over the tile
partitions that are registered on the instance (``DynamicPartitionsDefinition`` "tiles"), restricted to the tiles of
regions the code location still serves **and to the tiles where something changed**: a tile
asset missing, or stale in Dagster's data-version graph (a code version, an upstream partition
or an observed edit changed; ``assets/rebuild.py``, which also gives the dry run
``python -m assets.rebuild``). A month with nothing changed launches no run.  Run keys carry the month and the batch's tiles, so a tick evaluated twice
launches nothing twice.  Runs go through the instance's run queue; ``dagster_home/dagster.yaml``
limits how many of them run at once (see README, "Deployment").
"""

from dagster import (
    DefaultScheduleStatus,
    RunRequest,
    ScheduleEvaluationContext,
    SkipReason,
    schedule,
)

from farm_pipeline.core.errors import FarmSceneError
from resources.regions import RegionCatalog

from .partitions import TILES
from .tile_batch import BATCH_JOB_NAME, batch_run_config

__all__ = ["regional_rebuild_schedule", "rebuild_requests", "REBUILD_CRON", "REBUILD_BATCH", "SCHEDULES"]

#: 02:00 UTC on the first day of every month
REBUILD_CRON = "0 2 1 * *"
#: tiles per rebuild run (one region per run); a failing tile fails alone inside its run
REBUILD_BATCH = 64


def rebuild_requests(tile_keys, known_regions, period: str, batch: int = REBUILD_BATCH
                     ) -> tuple[list[RunRequest], list[str]]:
    """Run requests of one rebuild tick.

    Parameters
    ----------
    tile_keys : iterable of str
        Tile partition keys registered on the instance (``<region>__c<col>_r<row>``).
    known_regions : collection of str
        Names of the regions the code location serves; tiles of other regions are left out.
    period : str
        Label of the rebuild period (e.g. ``"2026-12"``), part of every run key.
    batch : int
        Tiles per run.

    Returns
    -------
    (list of RunRequest, list of str)
        ``farm_tile_batch_job`` requests of up to ``batch`` tiles of one region each, in key
        order (their tiles: ``assets.tile_batch.tiles_of_run_config(req.run_config)``), and the
        keys left out (unknown region).
    """
    if not period:
        raise ValueError("period must be a non-empty label")
    if batch < 1:
        raise ValueError("batch must be >= 1")
    known = set(known_regions)
    by_region: dict[str, list[str]] = {}
    skipped = []
    for key in sorted(set(tile_keys)):
        region = key.split("__", 1)[0]
        if region not in known:
            skipped.append(key)
            continue
        by_region.setdefault(region, []).append(key)
    requests = []
    for region, keys in by_region.items():
        for i in range(0, len(keys), batch):
            group = keys[i:i + batch]
            requests.append(RunRequest(
                run_key=f"rebuild:{period}:{group[0]}:{group[-1]}:{len(group)}", job_name=BATCH_JOB_NAME,
                run_config=batch_run_config(group),
                tags={"farm/trigger": "regional_rebuild", "farm/region": region, "farm/rebuild_period": period,
                      "farm/tiles": str(len(group))}))
    return requests, skipped


@schedule(
    name="regional_rebuild_schedule",
    cron_schedule=REBUILD_CRON,
    execution_timezone="UTC",
    job_name=BATCH_JOB_NAME,
    default_status=DefaultScheduleStatus.STOPPED,
    description="Monthly rebuild of the registered tiles where something changed (missing or stale assets; "
                f"farm_tile_batch_job runs of up to {REBUILD_BATCH} such tiles of one region; nothing changed: no run).",
)
def regional_rebuild_schedule(context: ScheduleEvaluationContext, regions: RegionCatalog):
    keys = context.instance.get_dynamic_partitions(TILES)
    if not keys:
        return SkipReason("no tiles registered: run register_tiles_job or start region_tiles_sensor first")
    try:
        known = regions.regions()
    except FarmSceneError as exc:
        return SkipReason(f"region catalog does not load: {exc}")
    when = context.scheduled_execution_time
    period = when.strftime("%Y-%m") if when is not None else "manual"
    from .rebuild import changed_tiles

    ours = [k for k in keys if k.split("__", 1)[0] in set(known)]
    changed = changed_tiles(context, regions, ours)
    requests, skipped = rebuild_requests([k for k in keys if k in changed or k not in set(ours)], known, period)
    if skipped:
        context.log.warning(f"{len(skipped)} registered tile(s) belong to regions no longer configured, "
                            f"left out: {skipped[:5]}{' ...' if len(skipped) > 5 else ''}")
    if not requests:
        if ours:
            return SkipReason(f"nothing changed: all {len(ours)} tile(s) of the configured regions are up to date")
        return SkipReason(f"none of the {len(keys)} registered tiles belongs to a configured region")
    return requests


SCHEDULES = [regional_rebuild_schedule]

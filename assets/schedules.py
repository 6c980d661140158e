"""Schedules: the monthly regional rebuild of every registered tile.

The paper's scenes are rebuilt when new imagery of a region arrives; imagery programmes such as
NAIP publish on a calendar, so a monthly rebuild is the regular case (the ``region_tiles_sensor``
of ``assets/registry.py`` covers the irregular one: a region config or imagery file that changed).

``regional_rebuild_schedule`` requests one run of ``farm_tile_job`` per tile partition that is
registered on the instance (``DynamicPartitionsDefinition`` "tiles"), restricted to the tiles of
regions the code location still serves **and to the tiles where something changed**: a tile
asset missing, or stale in Dagster's data-version graph (a code version, an upstream partition
or an observed edit changed; ``assets/rebuild.py``, which also gives the dry run
``python -m assets.rebuild``). A month with nothing changed launches no run.  Run keys carry the month, so a tick evaluated twice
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
from .registry import TILE_JOB_NAME

__all__ = ["regional_rebuild_schedule", "rebuild_requests", "REBUILD_CRON", "SCHEDULES"]

#: 02:00 UTC on the first day of every month
REBUILD_CRON = "0 2 1 * *"


def rebuild_requests(tile_keys, known_regions, period: str) -> tuple[list[RunRequest], list[str]]:
    """Run requests of one rebuild tick.

    Parameters
    ----------
    tile_keys : iterable of str
        Tile partition keys registered on the instance (``<region>__c<col>_r<row>``).
    known_regions : collection of str
        Names of the regions the code location serves; tiles of other regions are left out.
    period : str
        Label of the rebuild period (e.g. ``"2026-12"``), part of every run key.

    Returns
    -------
    (list of RunRequest, list of str)
        One request per tile, in key order, and the keys left out (unknown region).
    """
    if not period:
        raise ValueError("period must be a non-empty label")
    known = set(known_regions)
    requests, skipped = [], []
    for key in sorted(set(tile_keys)):
        region = key.split("__", 1)[0]
        if region not in known:
            skipped.append(key)
            continue
        requests.append(RunRequest(run_key=f"rebuild:{period}:{key}", partition_key=key,
                                   tags={"farm/trigger": "regional_rebuild", "farm/region": region,
                                         "farm/rebuild_period": period}))
    return requests, skipped


@schedule(
    name="regional_rebuild_schedule",
    cron_schedule=REBUILD_CRON,
    execution_timezone="UTC",
    job_name=TILE_JOB_NAME,
    default_status=DefaultScheduleStatus.STOPPED,
    description="Monthly rebuild of the registered tiles where something changed (missing or stale assets; "
                "one farm_tile_job run per such tile; nothing changed: no run).",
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

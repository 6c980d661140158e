"""Registering tiles as dynamic partitions: a job and a sensor that read the region configs."""


import hashlib
import json
import os

from dagster import (
    DefaultSensorStatus,
    OpExecutionContext,
    RunRequest,
    SensorEvaluationContext,
    SensorResult,
    job,
    op,
    sensor,
)

from resources.regions import RegionCatalog

from .partitions import TILES, tiles_partitions

__all__ = ["register_tiles", "register_tiles_job", "region_tiles_sensor", "region_fingerprints", "TILE_JOB_NAME"]

TILE_JOB_NAME = "farm_tile_job"


def register_tiles(instance, catalog: RegionCatalog, region: str | None = None) -> list[str]:
    """Add every tile key of the catalog's regions (or one region) as a partition; return the keys."""
    keys = catalog.tile_keys(region)
    existing = set(instance.get_dynamic_partitions(TILES))
    new = [k for k in keys if k not in existing]
    if new:
        instance.add_dynamic_partitions(TILES, new)
    return keys


@op(description="Read the region configs and add their tiles as partitions of the 'tiles' partition set.")
def register_region_tiles(context: OpExecutionContext, regions: RegionCatalog) -> list[str]:
    keys = register_tiles(context.instance, regions)
    context.log.info(f"{len(keys)} tiles registered over {len(regions.regions())} region(s)")
    return keys


@job(description="Register the tiles of every configured region as dynamic partitions.")
def register_tiles_job():
    register_region_tiles()


def _file_sig(path: str | None) -> str:
    if not path or "://" in path:
        return str(path)
    try:
        st = os.stat(path)
        return f"{path}:{st.st_size}:{st.st_mtime_ns}"
    except OSError:
        return f"{path}:missing"


def region_fingerprints(catalog: RegionCatalog) -> dict[str, str]:
    """A fingerprint per region of its config file and imagery/elevation files."""
    out = {}
    for p in catalog.region_configs:
        from farm_pipeline.config import load_region

        cfg = load_region(p)
        sig = "|".join([_file_sig(p), _file_sig(cfg.imagery_path), _file_sig(cfg.elevation_path)])
        out[cfg.name] = hashlib.sha256(sig.encode()).hexdigest()[:16]
    return out


@sensor(job_name=TILE_JOB_NAME, minimum_interval_seconds=60, default_status=DefaultSensorStatus.STOPPED,
        description="Registers tiles and launches a run per tile when a region config or its imagery changes.")
def region_tiles_sensor(context: SensorEvaluationContext, regions: RegionCatalog):
    old = json.loads(context.cursor) if context.cursor else {}
    now = region_fingerprints(regions)
    changed = [name for name, fp in now.items() if old.get(name) != fp]
    if not changed:
        return SensorResult(skip_reason="no region config or imagery changed", cursor=json.dumps(now, sort_keys=True))
    existing = set(context.instance.get_dynamic_partitions(TILES))
    keys = [k for name in changed for k in regions.tile_keys(name)]
    new = [k for k in keys if k not in existing]
    runs = [RunRequest(run_key=f"{k}:{now[k.split('__')[0]]}", partition_key=k) for k in keys]
    return SensorResult(
        run_requests=runs,
        dynamic_partitions_requests=[tiles_partitions.build_add_request(new)] if new else [],
        cursor=json.dumps(now, sort_keys=True),
    )


JOBS = [register_tiles_job]
SENSORS = [region_tiles_sensor]

"""Registering tiles as dynamic partitions: a job and a sensor that read the region configs."""


import contextlib
import hashlib
import json
import os
import time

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

__all__ = ["register_tiles", "register_keys", "open_instance", "instance_lock", "register_tiles_job",
           "region_tiles_sensor", "region_fingerprints", "TILE_JOB_NAME", "EVAL_JOB_NAME", "REGISTER_CHUNK"]

TILE_JOB_NAME = "farm_tile_job"
#: the evaluation job of one tile (fidelity_metrics), off the production path
EVAL_JOB_NAME = "farm_eval_job"

#: keys added per ``add_dynamic_partitions`` call: Dagster's sqlite storage binds every key
#: of a call as one SQL variable (``WHERE partition IN (?, ...)``), and sqlite allows 250,000
REGISTER_CHUNK = 1000


@contextlib.contextmanager
def instance_lock(dagster_home: str | os.PathLike | None = None):
    """An exclusive ``flock`` on ``$DAGSTER_HOME/.farm-instance.lock`` (no-op without a DAGSTER_HOME).

    Serialises the first use of a brand-new instance: Dagster creates the sqlite schemas on
    first open and two processes doing that at once fail (``table ... already exists``).
    """
    home = dagster_home or os.environ.get("DAGSTER_HOME")
    if not home:
        yield
        return
    import fcntl

    os.makedirs(home, exist_ok=True)
    with open(os.path.join(home, ".farm-instance.lock"), "a+") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def open_instance():
    """``DagsterInstance.get()`` with its storages created under :func:`instance_lock`.

    Every storage (runs, event log, schedules) is touched once inside the lock, so the
    schema of a brand-new ``DAGSTER_HOME`` is created by one process while the others wait.
    """
    from dagster import DagsterInstance

    with instance_lock():
        instance = DagsterInstance.get()
        instance.get_runs(limit=1)
        instance.get_dynamic_partitions(TILES)
        instance.all_instigator_state()
    return instance


def _is_duplicate_error(exc: BaseException) -> bool:
    msg = str(exc).lower()
    return (type(exc).__name__ == "IntegrityError" or "unique constraint" in msg or "already exists" in msg
            or "duplicate key" in msg)


def register_keys(instance, keys: list[str], chunk: int = REGISTER_CHUNK, attempts: int = 5) -> int:
    """Add the keys that are not partitions of ``tiles`` yet, ``chunk`` at a time; return how many were added.

    Idempotent under concurrency: when another process adds some of the same keys between
    our read and our insert, the insert fails on the unique constraint; the keys still
    missing are read again and retried.
    """
    existing = set(instance.get_dynamic_partitions(TILES))
    todo = list(dict.fromkeys(k for k in keys if k not in existing))
    added = 0
    for i in range(0, len(todo), chunk):
        part = todo[i:i + chunk]
        for attempt in range(attempts):
            try:
                instance.add_dynamic_partitions(TILES, part)
                added += len(part)
                break
            except Exception as exc:  # sqlalchemy IntegrityError / psycopg2 UniqueViolation
                if not _is_duplicate_error(exc) or attempt == attempts - 1:
                    raise
                time.sleep(0.05 * (attempt + 1))
                have = set(instance.get_dynamic_partitions(TILES))
                part = [k for k in part if k not in have]
                if not part:
                    break
    return added


def register_tiles(instance, catalog: RegionCatalog, region: str | None = None) -> list[str]:
    """Add every tile key of the catalog's regions (or one region) as a partition; return the keys.

    Only keys that are not partitions yet are added, in chunks, and two processes doing
    this at once both succeed (see :func:`register_keys`).
    """
    keys = catalog.tile_keys(region)
    register_keys(instance, keys)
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
        from farm_pipeline.core.config import load_region

        cfg = load_region(p)
        sig = "|".join([_file_sig(p), _file_sig(cfg.imagery_path), _file_sig(cfg.elevation_path)])
        out[cfg.name] = hashlib.sha256(sig.encode()).hexdigest()[:16]
    return out


@sensor(job_name=TILE_JOB_NAME, minimum_interval_seconds=60, default_status=DefaultSensorStatus.STOPPED,
        description="Registers tiles and launches a run per tile when a region config or its imagery changes "
                    "(on its first tick, only for tiles that are missing or stale).")
def region_tiles_sensor(context: SensorEvaluationContext, regions: RegionCatalog):
    old = json.loads(context.cursor) if context.cursor else {}
    now = region_fingerprints(regions)
    changed = [name for name, fp in now.items() if old.get(name) != fp]
    if not changed:
        return SensorResult(skip_reason="no region config or imagery changed", cursor=json.dumps(now, sort_keys=True))
    existing = set(context.instance.get_dynamic_partitions(TILES))
    keys = [k for name in changed for k in regions.tile_keys(name)]
    new = [k for k in keys if k not in existing]
    # a region seen before whose config or imagery changed: every tile (the imagery is no data
    # version); a region seen for the first time: only its tiles that are missing or stale
    first = [k for k in keys if k.split("__")[0] not in old and k in existing]
    if first:
        from .rebuild import changed_tiles

        todo = changed_tiles(context, regions, first)
        keys = [k for k in keys if k not in set(first) or k in todo]
    runs = [RunRequest(run_key=f"{k}:{now[k.split('__')[0]]}", partition_key=k) for k in keys]
    return SensorResult(
        run_requests=runs,
        dynamic_partitions_requests=[tiles_partitions.build_add_request(new[i:i + REGISTER_CHUNK])
                                     for i in range(0, len(new), REGISTER_CHUNK)],
        cursor=json.dumps(now, sort_keys=True),
    )


JOBS = [register_tiles_job]
SENSORS = [region_tiles_sensor]

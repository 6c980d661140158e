"""Batched tile runs: one Dagster run materialises many tiles (issue 18, item 4).

``farm_tile_job`` is one run per tile: ~250 events per tile (step start / output / success,
handled-output, materialisation-planned ...), each written to the run history as it happens,
and every input's data version looked up in the instance; that costs several CPU-seconds of
orchestration per tile, more than the stage work of a small tile, and ~1 MB of run history.

``farm_tile_batch_job`` is one run for a list of tiles.  It has ``BATCH_LANES`` ops
(``tile_lane_0`` ...), each given its share of the tiles in the run config
(:func:`batch_run_config`).  For each of its tiles a lane executes the tile job's asset steps in
process against a private in-memory instance (same asset code, IO manager, retry policy and
checks; upstream records from outside the tile run -- edit observations, ``region_fields``,
an earlier phase's assets -- are copied into it first), then reports into the batch run, on the
real instance, what a tile run would have: one ``AssetMaterialization`` per asset and tile
partition with the same metadata and data-version tags (code version, input data versions, input
event pointers rewritten to the real storage ids), and the asset check evaluations.  Lineage and
staleness are therefore the same as after ``farm_tile_job`` (tests/test_tile_batch.py checks
both); the run history holds ~30 events per tile instead of ~250.

Why not ``BackfillPolicy.multi_run``: a multi-partition run hands each asset step a partition
*range*, and every tile asset computes one tile (``context.partition_key``); ranges would need
every stage changed.  Why not ``DynamicOut`` (one step per tile): dagster-dask's executor plans
every step up front and cannot run dynamic steps (deploy/dask_executor.py), static lanes run on
every executor.

A failing tile fails alone: its steps are retried by ``TILE_RETRY_POLICY`` inside its tile run,
what it did materialise is reported, the lane goes on with its other tiles and fails at the end
with one line per failed tile (a ``Failure`` whose metadata lists them); neighbours' assets are
kept.  With the code location's multiprocess executor the lanes run in parallel processes, each
running its tiles' steps in process; on dask (deploy/dask_executor.py) each lane is a dask task.
"""

import os
import time

from dagster import (
    AssetCheckEvaluation,
    AssetKey,
    AssetMaterialization,
    AssetObservation,
    Config,
    DagsterEventType,
    ExpectationResult,
    Failure,
    MetadataValue,
    OpExecutionContext,
    op,
)

__all__ = ["BATCH_JOB_NAME", "BATCH_LANES", "batch_run_config", "farm_tile_batch_job", "run_tile_into",
           "lane_names", "batch_graph", "tiles_of_run_config", "JOBS"]

BATCH_JOB_NAME = "farm_tile_batch_job"
#: ops of a batch run: tiles are split between them (two cores: two lanes at once)
BATCH_LANES = 2

_QUIET = {"loggers": {"console": {"config": {"log_level": "WARNING"}}}}
_POINTER = "dagster/input_event_pointer/"  # dagster._core.definitions.data_version.INPUT_EVENT_POINTER_TAG_PREFIX


def lane_names(lanes: int = BATCH_LANES) -> list[str]:
    return [f"tile_lane_{i}" for i in range(lanes)]


def batch_run_config(keys, *, lanes: int = BATCH_LANES, selection=None, base: dict | None = None) -> dict:
    """Run config of ``farm_tile_batch_job`` for ``keys``: tile ``i`` goes to lane ``i % lanes``.

    ``selection``: only these tile assets (asset keys or names; e.g. one phase of run_region);
    ``base``: run config merged in (resources, loggers, execution).
    """
    keys = list(keys)
    if len(set(keys)) != len(keys):
        raise ValueError("a batch lists each tile once")
    sel = None if selection is None else [k.to_user_string() if isinstance(k, AssetKey) else str(k)
                                           for k in selection]
    ops = {name: {"config": {"tiles": keys[i::lanes], "selection": sel}}
           for i, name in enumerate(lane_names(lanes))}
    cfg = {**_QUIET, **(base or {})}
    cfg["ops"] = {**cfg.get("ops", {}), **ops}
    return cfg


def tiles_of_run_config(run_config: dict) -> list[str]:
    """The tiles a ``farm_tile_batch_job`` run config lists, in batch order (inverse of :func:`batch_run_config`)."""
    lanes = [((run_config.get("ops") or {}).get(n) or {}).get("config", {}).get("tiles", []) for n in
             sorted((run_config.get("ops") or {}), key=lambda n: int(n.rsplit("_", 1)[1]))]
    out = []
    for i in range(max((len(t) for t in lanes), default=0)):
        out += [t[i] for t in lanes if i < len(t)]
    return out


class LaneConfig(Config):
    tiles: list[str] = []
    #: asset names of the tile job to run (None: all of ``TILE_ASSET_KEYS``)
    selection: list[str] | None = None


_INNER_DEFS: dict = {}


def _inner_job(resources):
    """The tile job of a code location with the lane's own resources (cached per resource set)."""
    from assets.definitions import build_defs
    from assets.registry import TILE_JOB_NAME

    ident = tuple(sorted((k, id(v)) for k, v in resources.items()))
    if ident not in _INNER_DEFS:
        _INNER_DEFS.clear()
        defs = build_defs(**resources)
        _INNER_DEFS[ident] = (defs.resolve_job_def(TILE_JOB_NAME), defs.resolve_asset_graph(), resources)
    return _INNER_DEFS[ident][:2]


def _external_parents(graph, selection):
    """(parent asset key, partitioned?, is source?) of the selected assets, outside the selection."""
    sel = set(selection)
    out = {}
    for k in selection:
        for p in graph.get(k).parent_keys:
            if p not in sel and p not in out:
                node = graph.get(p)
                out[p] = (node.is_partitioned, node.is_external)
    return out


def _seed(inner, real, key, parents) -> dict[int, int]:
    """Copy the latest data-version record of every external parent (its partition ``key`` when
    partitioned) from ``real`` into ``inner``; returns {inner storage id: real storage id}."""
    ids = {}
    for p, (partitioned, source) in parents.items():
        pk = key if partitioned else None
        rec = real.get_latest_data_version_record(p, source, partition_key=pk)
        if rec is None:
            continue
        entry = rec.event_log_entry
        ev = entry.asset_materialization or entry.asset_observation
        if ev is None:
            continue
        tags = dict(ev.tags or {})
        if entry.asset_materialization is not None:
            inner.report_runless_asset_event(AssetMaterialization(asset_key=p, partition=pk, tags=tags))
        else:
            inner.report_runless_asset_event(AssetObservation(asset_key=p, partition=pk, tags=tags))
        got = inner.get_latest_data_version_record(p, source, partition_key=pk)
        if got is not None:
            ids[got.storage_id] = rec.storage_id
    return ids


def _retag(tags, ids: dict[int, int]) -> dict:
    out = {}
    for t, v in (tags or {}).items():
        if t.startswith(_POINTER) and v not in ("NULL", None):
            real = ids.get(int(v))
            v = str(real) if real is not None else "NULL"
        out[t] = v
    return out


def run_tile_into(context: OpExecutionContext, key: str, selection=None):
    """Materialise tile ``key`` (``selection`` of the tile assets, default all) in process on a
    private in-memory instance, yielding its materialisations and check results into ``context``'s run, then
    one ``ExpectationResult`` labelled ``tile <key>`` (success, failure summary, ``step_seconds``: the
    sum of the tile's step durations, ``pid``); returns ``(ok, message)`` (``yield from``).  See the module docstring."""
    from dagster import DagsterInstance
    from dagster._core.definitions.asset_checks.asset_check_evaluation import (
        AssetCheckEvaluationTargetMaterializationData,
    )

    from assets.definitions import TILE_ASSET_KEYS
    from assets.partitions import TILES
    from assets.run_region import failure_summary

    res_names = ("regions", "io_manager", "models")
    resources = {n: getattr(context.resources, n) for n in res_names}
    tile_job, graph = _inner_job(resources)
    sel = list(TILE_ASSET_KEYS) if selection is None else [AssetKey.from_user_string(s) if isinstance(s, str)
                                                            else s for s in selection]
    real = context.instance
    inner = DagsterInstance.ephemeral()
    try:
        inner.add_dynamic_partitions(TILES, [key])
        ids = _seed(inner, real, key, _external_parents(graph, sel))
        res = tile_job.execute_in_process(partition_key=key, instance=inner, raise_on_error=False, run_config=_QUIET,
                                          asset_selection=None if selection is None else sel)
        recs = inner.get_records_for_run(
            res.run_id, of_type={DagsterEventType.ASSET_MATERIALIZATION, DagsterEventType.ASSET_CHECK_EVALUATION,
                                 DagsterEventType.ASSET_OBSERVATION}, limit=100_000).records
        for rec in recs:
            ev = rec.event_log_entry.dagster_event
            if ev.event_type == DagsterEventType.ASSET_MATERIALIZATION:
                m = ev.event_specific_data.materialization
                yield AssetMaterialization(asset_key=m.asset_key, partition=m.partition, description=m.description,
                                           metadata=m.metadata, tags=_retag(m.tags, ids))
                # the event is stored once the generator resumes: map its id for downstream pointers
                got = real.get_latest_data_version_record(m.asset_key, False, partition_key=m.partition)
                if got is not None:
                    ids[rec.storage_id] = got.storage_id
            elif ev.event_type == DagsterEventType.ASSET_OBSERVATION:
                o = ev.event_specific_data.asset_observation
                yield AssetObservation(asset_key=o.asset_key, partition=o.partition, description=o.description,
                                       metadata=o.metadata, tags=o.tags)
            else:
                c = ev.event_specific_data
                target = c.target_materialization_data
                if target is not None:
                    real_id = ids.get(target.storage_id)
                    target = None if real_id is None else AssetCheckEvaluationTargetMaterializationData(
                        storage_id=real_id, run_id=context.run_id, timestamp=target.timestamp)
                context.log_event(AssetCheckEvaluation(
                    asset_key=c.asset_key, check_name=c.check_name, passed=c.passed, metadata=c.metadata,
                    target_materialization_data=target, severity=c.severity, description=c.description,
                    blocking=c.blocking, partition=c.partition))
        steps = sum(e.event_specific_data.duration_ms for e in res.all_events if e.is_step_success) / 1000.0
        ok, msg = res.success, ("" if res.success else failure_summary(res))
        # the tile's outcome, one event: what a tile run's status would say (the UI's run log)
        yield ExpectationResult(success=ok, label=f"tile {key}", description=msg or None,
                                metadata={"tile": key, "step_seconds": round(steps, 3), "pid": os.getpid()})
        return ok, msg
    finally:
        inner.dispose()


def _lane(context: OpExecutionContext, config: LaneConfig):
    from assets.partitions import TILES

    if not config.tiles:
        return
    registered = set(context.instance.get_dynamic_partitions(TILES))
    unknown = [k for k in config.tiles if k not in registered]
    if unknown:
        raise Failure(description=f"tile keys not registered as '{TILES}' partitions: {unknown[:5]}"
                                  f"{' ...' if len(unknown) > 5 else ''} (register the region first)",
                      allow_retries=False)
    failed = {}
    for i, key in enumerate(config.tiles, 1):
        t0 = time.perf_counter()
        ok, msg = yield from run_tile_into(context, key, config.selection)
        context.log.info(f"[{i}/{len(config.tiles)}] {key}: {'ok' if ok else 'FAILED: ' + msg} "
                         f"({time.perf_counter() - t0:.1f} s, pid {os.getpid()})")
        if not ok:
            failed[key] = msg
    if failed:
        raise Failure(description=f"{len(failed)} of {len(config.tiles)} tile(s) failed: "
                                  + "; ".join(f"{k}: {m}" for k, m in failed.items()),
                      metadata={"failed_tiles": MetadataValue.json(failed)}, allow_retries=False)


def _make_lane(name: str):
    @op(name=name, out={}, required_resource_keys={"regions", "io_manager", "models"}, tags={"farm/kind": "tile"},
        description="Materialise this lane's tiles (run config ``tiles``), each tile's steps in this process.")
    def lane(context: OpExecutionContext, config: LaneConfig):
        yield from _lane(context, config)

    return lane


_LANE_OPS: dict = {}


def batch_graph(lanes: int = BATCH_LANES):
    """The graph of a batch run with ``lanes`` lane ops (``tile_lane_0`` ...); cached per count."""
    from dagster import GraphDefinition

    if lanes < 1:
        raise ValueError("a batch has at least one lane")
    for name in lane_names(lanes):
        if name not in _LANE_OPS:
            _LANE_OPS[name] = _make_lane(name)
    return GraphDefinition(name=BATCH_JOB_NAME if lanes == BATCH_LANES else f"{BATCH_JOB_NAME}_{lanes}",
                           node_defs=[_LANE_OPS[n] for n in lane_names(lanes)],
                           description="Materialise many tiles in one run (run config: each lane's `tiles`); each "
                                       "tile's assets and checks are reported under its own partition; a failing "
                                       "tile fails its lane, not its neighbours.")


farm_tile_batch_job = batch_graph().to_job(name=BATCH_JOB_NAME, tags={"farm/kind": "tile"})


JOBS = [farm_tile_batch_job]

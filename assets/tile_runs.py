"""Tile runs of ``python -m assets.run_region``: every step of a tile in one process, tiles in parallel.

The multiprocess executor of the code location (:data:`assets.definitions.TILE_EXECUTOR`, what the
daemon and the UI launch) forks one process per step: ~25 per tile with the checks, each of which
rebuilds the job, opens the instance and re-reads its inputs, ~20-30 CPU-s per tile (docs/PROFILE.md).
The command line instead executes each tile's run with the in-process executor
(``execute_in_process``: one process, steps in order, the same events, materialisations, data
versions and check results in the instance) and gets its parallelism across tiles: ``workers``
worker processes, each forked from a forkserver that has imported the pipeline once
(:data:`assets.definitions.FORKSERVER_PRELOAD`), each running one tile's run at a time.

A worker sets torch's and OpenCV's thread pools to its share of the cores (the artifacts are
byte-identical at any thread count: tests/system/test_determinism.py).  A worker that dies
(out of memory, killed) fails the tiles it had not finished; its STARTED run is marked failed
by :func:`assets.run_monitor.fail_dead_runs` (the run's ``farm/pid`` tag names the worker).
"""

from __future__ import annotations

import os
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

__all__ = ["TileOutcome", "run_tile", "run_tiles", "default_workers", "execute_in_process", "in_process_tile_job",
           "in_process_eval_job"]

_QUIET = {"loggers": {"console": {"config": {"log_level": "WARNING"}}}}


@dataclass
class TileOutcome:
    """What became of one tile: its position in the key list, success, seconds, run ids."""

    index: int
    key: str
    ok: bool
    seconds: float
    evaluated: bool = False  # the evaluation run was asked for and ran
    eval_ok: bool = True
    eval_seconds: float = 0.0
    message: str = ""  # failure summary (one line per failed step)
    run_ids: list[str] = field(default_factory=list)
    pid: int = 0


def default_workers(n_tiles: int) -> int:
    """``$FARM_TILE_WORKERS``, else 2 (two cores: two tiles at once), never more than the tiles."""
    try:
        n = int(os.environ.get("FARM_TILE_WORKERS", "") or 2)
    except ValueError:
        n = 2
    return max(1, min(n, n_tiles))


def _in_process(job_name: str):
    from dagster import in_process_executor

    from assets.definitions import defs

    return defs.resolve_job_def(job_name).with_executor_def(in_process_executor)


def in_process_tile_job():
    """The code location's tile job with the in-process executor (module scope, so ``reconstructable``)."""
    from assets.registry import TILE_JOB_NAME

    return _in_process(TILE_JOB_NAME)


def in_process_eval_job():
    """The code location's evaluation job with the in-process executor."""
    from assets.registry import EVAL_JOB_NAME

    return _in_process(EVAL_JOB_NAME)


class RunResult:
    """What a caller of :func:`execute_in_process` gets: ``success``, ``run_id`` and ``all_events``."""

    def __init__(self, success: bool, run_id: str, all_events: list):
        self.success, self.run_id, self.all_events = success, run_id, all_events


def execute_in_process(job_fn, instance, partition_key: str, *, tags=None, run_config=None,
                       asset_selection=None) -> RunResult:
    """Run one partition of ``job_fn()`` (a module-level function returning a job with the in-process
    executor) in this process, through Dagster's public ``execute_job``.

    Unlike ``JobDefinition.execute_in_process``, which keeps every step's output in memory until the
    run ends (its result can return them: the rasters, the plant table and the glb of a tile, ~0.6 GB
    at 512 m; docs/PROFILE.md), ``execute_job`` keeps none: each step loads its inputs from the IO
    manager, as the multiprocess executor does, so a worker's memory is that of its current step.
    The run, its events, materialisations, data versions and check evaluations are recorded in
    ``instance`` the same way.
    """
    from dagster import execute_job

    recon = _reconstructable(job_fn)
    # the tags execute_in_process gives a partition's run (dagster/partition, dagster/partition_set)
    tags = {**recon.get_definition().get_tags_for_partition_key(
        partition_key, selected_asset_keys=asset_selection), **(tags or {})}
    with execute_job(recon, instance=instance, run_config=run_config, tags=tags,
                     raise_on_error=False,
                     asset_selection=list(asset_selection) if asset_selection is not None else None) as res:
        return RunResult(res.success, res.run_id, list(res.all_events))


_RECON: dict = {}


def _reconstructable(job_fn):
    """One ReconstructableJob per job function and process (its definition is cached inside it)."""
    from dagster import reconstructable

    if job_fn not in _RECON:
        _RECON[job_fn] = reconstructable(job_fn)
    return _RECON[job_fn]


# state of a worker process (or of the calling process when it runs the tiles itself)
_STATE: dict = {}


def _setup(threads: int | None = None, instance=None) -> dict:
    if instance is not None and _STATE.get("instance") is not instance:
        _STATE.clear()
        _STATE["given"] = instance
    if "instance" not in _STATE:
        from assets.registry import open_instance

        _STATE.update(instance=_STATE.pop("given", None) or open_instance())
    if threads:
        try:
            import torch

            torch.set_num_threads(threads)
        except ImportError:  # pragma: no cover - torch is a dependency
            pass
        import cv2

        cv2.setNumThreads(threads)
    return _STATE


def _watch_parent(parent: int, interval: float = 1.0) -> None:
    """End this worker when the process that started the pool is gone (killed: no orphan goes on
    computing tiles; its STARTED run is failed by the next ``fail_dead_runs``)."""
    import threading

    def watch():
        while True:
            time.sleep(interval)
            try:
                os.kill(parent, 0)
            except ProcessLookupError:
                os._exit(1)
            except PermissionError:  # pragma: no cover - alive, another user's pid
                pass

    threading.Thread(target=watch, name="farm-parent-watch", daemon=True).start()


def _init_worker(threads: int, parent: int) -> None:
    _watch_parent(parent)
    _setup(threads)


def run_tile(index: int, key: str, evaluate: bool, selection=None) -> TileOutcome:
    """Execute the tile job of ``key`` in this process (then the evaluation job when ``evaluate``);
    ``selection``: only these asset keys of the tile job (one phase of a two-phase region run)."""
    from assets.run_monitor import run_tags
    from assets.run_region import failure_summary

    st = _setup()
    t0 = time.perf_counter()
    res = execute_in_process(in_process_tile_job, st["instance"], key, tags=run_tags(), run_config=_QUIET,
                             asset_selection=selection)
    out = TileOutcome(index, key, res.success, time.perf_counter() - t0, run_ids=[res.run_id], pid=os.getpid())
    if not res.success:
        out.message = failure_summary(res)
        return out
    if evaluate:
        t1 = time.perf_counter()
        res = execute_in_process(in_process_eval_job, st["instance"], key, tags=run_tags(), run_config=_QUIET)
        out.evaluated, out.eval_ok, out.eval_seconds = True, res.success, time.perf_counter() - t1
        out.run_ids.append(res.run_id)
        if not res.success:
            out.message = failure_summary(res)
    return out


def run_tiles(keys: Sequence[str], workers: int = 1, evaluate_every: int = 0,
              instance=None, selection=None) -> Iterator[TileOutcome]:
    """Run every tile of ``keys`` (in-process runs), ``workers`` tiles at once; yield each as it ends.

    ``evaluate_every`` N > 0 also evaluates the 1st, (N+1)-th, ... tile of ``keys`` after its tile run.
    With one worker (or one tile) the tiles run in this process, in order (in ``instance`` when
    given, else in :func:`assets.registry.open_instance`'s); workers open their own.
    """
    jobs = [(i, k, bool(evaluate_every) and i % evaluate_every == 0, selection) for i, k in enumerate(keys)]
    workers = max(1, min(workers, len(jobs)))
    if workers == 1:
        _setup(instance=instance)
        for j in jobs:
            yield run_tile(*j)
        return
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    from assets.definitions import FORKSERVER_PRELOAD

    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload(FORKSERVER_PRELOAD)
    threads = max(1, (os.cpu_count() or workers) // workers)
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_init_worker,
                             initargs=(threads, os.getpid())) as pool:
        pending = {pool.submit(run_tile, *j): j for j in jobs}
        broken = False
        try:
            while pending:
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for fut in done:
                    i, key, _ev, _sel = pending.pop(fut)
                    try:
                        yield fut.result()
                    except BrokenProcessPool:
                        broken = True
                        yield TileOutcome(i, key, False, 0.0, message="the worker process died (killed or out of "
                                                                      "memory) before the tile's run ended")
                    except Exception as exc:  # the worker could not run the tile at all
                        yield TileOutcome(i, key, False, 0.0, message=f"{type(exc).__name__}: {exc}")
        finally:
            for fut in pending:
                fut.cancel()
    if broken:
        from assets.run_monitor import fail_dead_runs

        fail_dead_runs(instance if instance is not None else _setup()["instance"])

"""Command line: register the tiles of regions and materialise every tile through Dagster.

    python -m assets.run_region                  # every bundled sample region
    python -m assets.run_region data_samples/naip_kansas/region.yaml --tiles naip_kansas__c000_r000
    python -m assets.run_region --evaluate          # and score every tile (fidelity_metrics, sec. 8)
    python -m assets.run_region --evaluate-every 10 # score every 10th tile only
    python -m assets.run_region --workers 1         # one tile at a time, in this process

Each tile is one Dagster run whose steps execute in one process (the in-process executor: no
per-step process, ~20-30 CPU-s per tile cheaper than the multiprocess executor); two tiles run at
once by default, in two worker processes (``--workers`` / ``$FARM_TILE_WORKERS``; assets/tile_runs.py).

Evaluation (``farm_eval_job``: ``fidelity_metrics``) is not part of a production tile run; with
``--evaluate`` / ``--evaluate-every`` it runs after the tile's product assets, and
``fidelity_summary`` is then rebuilt over the tiles that have metrics.

The tiles run in two phases: every tile up to its field decisions (``TILE_PHASE_A_KEYS``), then
``region_fields`` (fields crossing seams decided once, docs/REGION.md §5), then the rest of every
tile; then the region-level assets (``region_road_graph``, ``region_render``, ``region_tileset``)
that are missing or whose tiles changed are rebuilt in one run (``farm_region_job``;
assets/region_state.py). ``--no-region`` runs each tile in one pass with its own field decisions
and builds no region asset.

Runs are recorded in the Dagster instance of ``$DAGSTER_HOME`` (the project-local
``dagster_home/`` by default), so ``dagster dev`` shows them afterwards.
"""

import argparse
import os
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _user_error(err) -> str:
    # the user code's exception, not Dagster's wrappers (step execution error; a retry request)
    while err.cause is not None and err.cls_name in ("DagsterExecutionStepExecutionError", "RetryRequestedFromPolicy"):
        err = err.cause
    return err.message


def _first_line(msg: str) -> str:
    return msg.strip().splitlines()[0] if msg.strip() else msg


def failure_summary(result) -> str:
    """One line per failed step of an in-process run: ``step: message`` (the InputError's own line when it is one;
    after retries ran out, with the last try's error)."""
    out = []
    last_retry = {}  # step -> the error of its last try that was retried
    for e in result.all_events:
        if e.event_type_value == "STEP_UP_FOR_RETRY" and getattr(e.event_specific_data, "error", None) is not None:
            last_retry[e.step_key] = _first_line(_user_error(e.event_specific_data.error))
        if not e.is_step_failure:
            continue
        data = e.step_failure_data
        ufd = getattr(data, "user_failure_data", None)
        if ufd is not None and ufd.description:
            msg = ufd.description
        elif data.error is not None:
            msg = _user_error(data.error)
        else:
            msg = e.message or "step failed"
        msg = _first_line(msg)
        if e.step_key in last_retry and last_retry[e.step_key] not in msg:
            msg = f"{msg} (last try: {last_retry[e.step_key]})"
        out.append(f"{e.step_key}: {msg}")
    if not out:
        msgs = [e.message for e in result.all_events if e.is_failure]
        return msgs[-1] if msgs else "see the run log"
    return "; ".join(out)


_QUIET = {"loggers": {"console": {"config": {"log_level": "WARNING"}}}}


def use_regions(configs) -> None:
    """Before the code location is imported: ``DAGSTER_HOME`` defaults to the project-local
    instance, and region YAML files named on the command line become ``FARM_REGIONS``."""
    os.environ.setdefault("DAGSTER_HOME", str(REPO / "dagster_home"))
    if configs:
        os.environ["FARM_REGIONS"] = os.pathsep.join(str(Path(c).resolve()) for c in configs)


def build_region_assets(instance, *, with_summary: bool = False, only=None) -> bool:
    """After the tiles: observe the tile digests and rebuild the region-level assets that are
    missing or stale (assets/region_state.py), in one in-process run; ``fidelity_summary`` only
    ``with_summary`` (tiles were evaluated); ``only``: just these asset names. Returns False when
    the run failed."""
    from dagster import AssetKey

    from assets.definitions import REGION_JOB_NAME, defs
    from assets.region_state import observe_tile_digests, region_assets_to_rebuild

    observe_tile_digests(instance)
    graph = defs.resolve_asset_graph()
    names = [k.to_user_string() for k in graph.get_all_asset_keys()]
    include = {n for n in names if (with_summary or n != "fidelity_summary") and (only is None or n in only)}
    todo = region_assets_to_rebuild(instance, graph, include=include)
    if not todo:
        print("region assets: up to date", flush=True)
        return True
    t0 = time.perf_counter()
    res = defs.resolve_job_def(REGION_JOB_NAME).execute_in_process(
        instance=instance, raise_on_error=False, run_config=_QUIET,
        asset_selection=[AssetKey(n) for n in sorted(todo)], tags={"farm/trigger": "run_region"})
    what = ", ".join(f"{n} ({why})" for n, why in sorted(todo.items()))
    if res.success:
        print(f"region assets: {what}: ok ({time.perf_counter() - t0:.1f} s)", flush=True)
    else:
        print(f"region assets: {what}: FAILED: {failure_summary(res)}", flush=True)
    return res.success


def _main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("configs", nargs="*", help="region YAML files (default: every data_samples/*/region.yaml)")
    ap.add_argument("--tiles", nargs="*", help="only these tile keys")
    ap.add_argument("--evaluate", action="store_true",
                    help="also run the evaluation (fidelity_metrics) of every tile, then fidelity_summary")
    ap.add_argument("--evaluate-every", type=int, metavar="N",
                    help="evaluate every N-th tile only (1 = every tile, as --evaluate)")
    ap.add_argument("--no-region", action="store_true",
                    help="do not rebuild the region-level assets (road graph, render mosaic, tileset) afterwards")
    ap.add_argument("--workers", type=int, metavar="N",
                    help="tiles run at once, each tile's steps in one worker process "
                         "(default $FARM_TILE_WORKERS, else 2; 1 = every tile in this process)")
    args = ap.parse_args(argv)
    use_regions(args.configs)

    from assets.definitions import RESOURCES, TILE_ASSET_KEYS
    from assets.registry import open_instance
    from assets.run_monitor import fail_dead_runs

    instance = open_instance()  # a new DAGSTER_HOME's schema is created by one process at a time
    stale = fail_dead_runs(instance)  # runs left STARTED by a killed process would block the run queue
    if stale:
        print(f"marked {len(stale)} run(s) failed whose process is gone: {', '.join(stale)}", flush=True)
    keys = registered_tiles(instance, RESOURCES, args.tiles)
    if keys is None:
        return 2
    if args.evaluate_every is not None and args.evaluate_every < 1:
        print("error: --evaluate-every must be >= 1", file=sys.stderr)
        return 2
    if args.workers is not None and args.workers < 1:
        print("error: --workers must be >= 1", file=sys.stderr)
        return 2
    every = args.evaluate_every or (1 if args.evaluate else 0)
    from assets.tile_runs import default_workers, run_tiles

    workers = args.workers or default_workers(len(keys))
    evaluated = 0
    print(f"{len(keys)} tiles, {len(TILE_ASSET_KEYS)} assets per tile "
          f"({', '.join(k.to_user_string() for k in TILE_ASSET_KEYS)})"
          + (f", {min(workers, len(keys))} at once" if min(workers, len(keys)) > 1 else ""), flush=True)
    failed = []
    t_all = time.perf_counter()
    from assets.definitions import FEEDING_REGION_KEYS, TILE_PHASE_A_KEYS, TILE_PHASE_C_KEYS

    selection = None
    if not args.no_region and FEEDING_REGION_KEYS:
        # two phases, so a field that crosses a seam is decided once for the region (docs/REGION.md §5):
        # every tile up to its field decisions, then region_fields, then the rest of every tile
        feeding = {k.to_user_string() for k in FEEDING_REGION_KEYS}
        for done, r in enumerate(run_tiles(keys, workers=workers, instance=instance, selection=TILE_PHASE_A_KEYS), 1):
            if not r.ok:
                failed.append(r.key)
                print(f"[{done}/{len(keys)}] {r.key}: fields ... FAILED ({r.seconds:.1f} s): {r.message}", flush=True)
            else:
                print(f"[{done}/{len(keys)}] {r.key}: fields ... ok ({r.seconds:.1f} s)", flush=True)
        if len(failed) == len(keys) or not build_region_assets(instance, only=feeding):
            print(f"\ndone: 0/{len(keys)} tiles in {time.perf_counter() - t_all:.1f} s")
            return 1
        keys = [k for k in keys if k not in set(failed)]
        selection = TILE_PHASE_C_KEYS
    for done, r in enumerate(run_tiles(keys, workers=workers, evaluate_every=every, instance=instance,
                                       selection=selection), 1):
        head = f"[{done}/{len(keys)}] {r.key} ..."
        evaluated += r.evaluated and r.eval_ok
        if not r.ok:
            failed.append(r.key)
            print(f"{head} FAILED ({r.seconds:.1f} s): {r.message}", flush=True)
        elif r.evaluated and not r.eval_ok:
            failed.append(r.key)
            print(f"{head} evaluation FAILED ({r.eval_seconds:.1f} s): {r.message}", flush=True)
        elif r.evaluated:
            print(f"{head} ok ({r.seconds:.1f} s, evaluated in {r.eval_seconds:.1f} s)", flush=True)
        else:
            print(f"{head} ok ({r.seconds:.1f} s)", flush=True)
    if not args.no_region and len(failed) < len(keys):
        if not build_region_assets(instance, with_summary=bool(evaluated)):
            return 1
    root = RESOURCES["io_manager"].root
    total = len(set(keys) | set(failed))
    print(f"\ndone: {total - len(failed)}/{total} tiles in {time.perf_counter() - t_all:.1f} s")
    print(f"artifacts: {root}/<asset>/<tile>.<ext>")
    print(f"dagster instance: {os.environ['DAGSTER_HOME']}")
    print("open the UI:  bash scripts/ui.sh   (then browse http://127.0.0.1:3000)")
    return 1 if failed else 0


def _storage_error(exc: BaseException) -> str | None:
    """The one-line problem of an error of the Dagster instance's storage, else None."""
    import errno

    try:
        import sqlalchemy.exc as sa_exc
    except ImportError:  # pragma: no cover - dagster always brings sqlalchemy
        sa_exc = None
    if sa_exc is not None and isinstance(exc, sa_exc.SQLAlchemyError):
        # never the statement and its parameters (a registration error printed 7.3 MB of them)
        orig = getattr(exc, "orig", None)
        return f"{type(orig or exc).__name__}: {str(orig if orig is not None else exc).splitlines()[0][:300]}"
    if isinstance(exc, OSError) and exc.errno in (errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EIO):
        where = f" ({exc.filename})" if exc.filename else ""
        return f"{exc.strerror or exc}{where}"
    import sqlite3

    if isinstance(exc, sqlite3.Error):
        return f"{type(exc).__name__}: {str(exc).splitlines()[0][:300] if str(exc) else ''}"
    return None


def locked_sqlite_files(home) -> list[str]:
    """The sqlite databases of a Dagster instance folder that another process holds locked (a write
    transaction open: ``BEGIN IMMEDIATE`` cannot start), in path order."""
    import sqlite3

    out = []
    for p in sorted(Path(home).glob("*/**/*.db")) if home and Path(home).is_dir() else []:
        try:
            con = sqlite3.connect(f"file:{p}?mode=rw", uri=True, timeout=0.05)
        except sqlite3.Error:
            continue
        try:
            con.execute("BEGIN IMMEDIATE")
            con.rollback()
        except sqlite3.OperationalError as exc:
            if "locked" in str(exc) or "busy" in str(exc):
                out.append(str(p))
        finally:
            con.close()
    return out


def storage_error_message(exc: BaseException) -> str | None:
    """The one-line ``error: ...`` of an error of the Dagster instance's storage (full, broken, or a
    run-history database locked by another process, naming the file), else None."""
    problem = _storage_error(exc)
    if problem is None:
        return None
    home = os.environ.get("DAGSTER_HOME", "?")
    if "database is locked" in problem or "database table is locked" in problem:
        files = locked_sqlite_files(home)
        which = ", ".join(files) if files else f"a database under {home}"
        return (f"error: Dagster instance at {home}: the run history is locked by another process ({which}; "
                f"{problem}); wait for that process to end or stop it, then run again")
    fn = getattr(exc, "filename", None) if isinstance(exc, OSError) else None
    where = (f"Dagster instance at {home}" if not fn or str(fn).startswith(str(Path(home).resolve()))
             or str(fn).startswith(home) else str(fn))
    return f"error: {where}: disk full / storage error: {problem}"


def registered_tiles(instance, resources, wanted=None) -> list[str] | None:
    """Check the model weights (a broken file fails here, before any run), register every tile of
    the catalog, record the edits' current data versions (:func:`assets.rebuild.observe_edits`:
    the runs record them) and return the tile keys, only ``wanted`` where given; ``None`` after
    printing one ``error:`` line (a bad region, weights file or an unknown tile key)."""
    from assets.rebuild import observe_edits
    from assets.registry import register_tiles
    from farm_pipeline.core.errors import FarmSceneError

    catalog = resources["regions"]
    try:
        resources["models"].check()
        keys = register_tiles(instance, catalog)
        observe_edits(instance, catalog, keys)
    except FarmSceneError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return None
    if wanted:
        unknown = sorted(set(wanted) - set(keys))
        if unknown:
            print(f"error: unknown tile keys {unknown}", file=sys.stderr)
            return None
        keys = [k for k in keys if k in set(wanted)]
    return keys


def with_storage_errors(entry, argv=None) -> int:
    """``entry(argv)`` (a command's main), with a full, broken or locked Dagster instance storage
    reported in one line (:func:`storage_error_message`, rc 2) instead of a traceback."""
    try:
        return entry(argv)
    except Exception as exc:
        msg = storage_error_message(exc)
        if msg is None:
            raise
        print(f"\n{msg}", file=sys.stderr)
        return 2


def main(argv=None) -> int:
    """:func:`_main` through :func:`with_storage_errors`."""
    return with_storage_errors(_main, argv)


if __name__ == "__main__":
    sys.exit(main())

"""Command line: materialise a region's tiles in batched runs on an existing dask cluster.

    python -m deploy.dask_batch --address tcp://SCHEDULER:8786 REGION.yaml [--tiles K ...] [--batch 64]

Registers the region's tiles on the instance of ``$DAGSTER_HOME`` (PostgreSQL for several
machines: deploy/dagster.postgres.yaml and ``$DAGSTER_PG_URL``), then runs
``farm_tile_batch_job_dask`` (deploy/dask_executor.py) once per ``--batch`` tiles, with one lane
per dask worker (``--lanes``, default: the workers the scheduler has): each lane is a dask task
whose tiles' steps run in that worker process and write to the artifact root
``$FARM_ARTIFACT_ROOT`` (``--root``), which every worker must see at the same path.  Prints one
line per tile and exits 1 when a tile failed (its neighbours' assets are kept), 2 on bad input.
"""

from __future__ import annotations

import argparse
import os
import sys
import time


def _main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("configs", nargs="+", help="region YAML files")
    ap.add_argument("--address", required=True, help="the dask scheduler, e.g. tcp://10.0.0.1:8786")
    ap.add_argument("--tiles", nargs="*", help="only these tile keys")
    ap.add_argument("--batch", type=int, default=64, help="tiles per run (default 64)")
    ap.add_argument("--lanes", type=int, help="lanes per run (default: the scheduler's workers)")
    ap.add_argument("--root", help="artifact root (default $FARM_ARTIFACT_ROOT, else the IO manager's default)")
    args = ap.parse_args(argv)
    if args.batch < 1 or (args.lanes is not None and args.lanes < 1):
        print("error: --batch and --lanes must be >= 1", file=sys.stderr)
        return 2
    from assets.run_region import use_regions

    use_regions(args.configs)
    from dagster import DagsterEventType, execute_job

    from assets.definitions import RESOURCES
    from assets.registry import open_instance
    from assets.tile_batch import batch_run_config
    from deploy.dask_executor import reconstructable_batch_job

    instance = open_instance()
    if not instance.is_persistent:
        print("error: the dask workers need a persistent, shared Dagster instance: set DAGSTER_HOME",
              file=sys.stderr)
        return 2
    from assets.run_region import registered_tiles

    keys = registered_tiles(instance, RESOURCES, args.tiles)
    if keys is None:
        return 2
    lanes = args.lanes
    if lanes is None:
        import dask.distributed

        try:
            with dask.distributed.Client(args.address, timeout=30) as client:
                lanes = max(1, len(client.scheduler_info()["workers"]))
        except OSError as exc:
            print(f"error: no dask scheduler answers at {args.address}: {exc}", file=sys.stderr)
            return 2
    root = args.root or os.environ.get("FARM_ARTIFACT_ROOT") or RESOURCES["io_manager"].root
    base = {"execution": {"config": {"cluster": {"existing": {"address": args.address}}}},
            "resources": {"regions": {"config": {"region_configs": [os.path.abspath(c) for c in args.configs]}},
                          "io_manager": {"config": {"root": os.path.abspath(root)}}}}
    job = reconstructable_batch_job(lanes)
    failed, t_all = [], time.perf_counter()
    for start in range(0, len(keys), args.batch):
        group = keys[start:start + args.batch]
        t0 = time.perf_counter()
        with execute_job(job, instance=instance, run_config=batch_run_config(group, lanes=lanes, base=base),
                         raise_on_error=False, tags={"farm/trigger": "dask_batch"}) as res:
            recs = instance.get_records_for_run(res.run_id, of_type=DagsterEventType.STEP_EXPECTATION_RESULT,
                                                limit=100_000).records
        outcomes = {}
        for r in recs:
            e = r.event_log_entry.dagster_event.event_specific_data.expectation_result
            if (e.label or "").startswith("tile "):
                outcomes[e.metadata["tile"].value] = e
        for k in group:
            o = outcomes.get(k)
            if o is None or not o.success:
                failed.append(k)
                why = (o.description if o is not None else "its lane did not run it (see the run's log)") or ""
                print(f"{k}: FAILED: {why}", flush=True)
            else:
                print(f"{k}: ok ({o.metadata['step_seconds'].value:.1f} s of steps, worker pid "
                      f"{o.metadata['pid'].value})", flush=True)
        print(f"run {res.run_id}: {len(group)} tile(s), {lanes} lane(s), {time.perf_counter() - t0:.1f} s", flush=True)
    print(f"\ndone: {len(keys) - len(failed)}/{len(keys)} tiles in {time.perf_counter() - t_all:.1f} s")
    return 1 if failed else 0


def main(argv=None) -> int:
    """:func:`_main`, with a full, broken or locked instance storage reported in one line (rc 2)."""
    from assets.run_region import with_storage_errors

    return with_storage_errors(_main, argv)


if __name__ == "__main__":
    sys.exit(main())

"""Prune old runs from the Dagster instance (run history grows with every rebuild).

    python -m assets.prune_runs --older-than-days 90             # delete finished runs older than 90 days
    python -m assets.prune_runs --older-than-days 90 --dry-run   # only list them
    python -m assets.prune_runs --older-than-days 0 --keep-latest  # everything not needed for staleness

Dagster 1.13 has no retention setting for runs (the instance's ``retention:`` block covers
schedule and sensor ticks only), so this uses the public ``DagsterInstance.delete_run``, which
removes the run and its events from the run storage, the event log and the index.

A run is **kept** when it is not finished (queued, starting, started, cancelling) or when it
holds the latest materialisation or observation of some asset partition: deleting that event
would make the partition look missing (or its edits source unobserved) and Dagster would
rebuild it.  Runs that were superseded by a newer materialisation of everything they wrote,
and failed or cancelled runs, are deleted once older than ``--older-than-days``.

On a SQLite instance the emptied per-run database file (``history/runs/<run_id>.db``) is
removed too, and ``--vacuum`` compacts the index afterwards.
"""

from __future__ import annotations

import argparse
import datetime as dt
import os
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

__all__ = ["protected_run_ids", "prune_runs", "main"]

_CHUNK = 2000


def protected_run_ids(instance) -> set[str]:
    """Run ids that hold the latest materialisation or observation of an asset (partition)."""
    from dagster import DagsterEventType, EventRecordsFilter

    import warnings

    warnings.filterwarnings("ignore", message="Use fetch_(materializations|observations) instead")
    keep: set[str] = set()
    storage = instance.event_log_storage
    for key in instance.get_asset_keys():
        for etype in (DagsterEventType.ASSET_MATERIALIZATION, DagsterEventType.ASSET_OBSERVATION):
            ids = sorted(set(storage.get_latest_storage_id_by_partition(key, etype).values()))
            for i in range(0, len(ids), _CHUNK):
                recs = instance.get_event_records(
                    EventRecordsFilter(event_type=etype, asset_key=key, storage_ids=ids[i:i + _CHUNK]),
                    limit=_CHUNK)
                keep.update(r.run_id for r in recs)
            # unpartitioned assets (region_tileset, fidelity_summary): the latest event overall
            recs = instance.get_event_records(EventRecordsFilter(event_type=etype, asset_key=key),
                                              limit=1, ascending=False)
            for r in recs:
                if r.event_log_entry.dagster_event is not None and \
                        r.event_log_entry.dagster_event.partition is None:
                    keep.add(r.run_id)
    return keep


def prune_runs(instance, older_than_days: float, *, dry_run: bool = False, vacuum: bool = False,
               keep_latest: bool = True) -> list[str]:
    """Delete finished runs last updated more than ``older_than_days`` ago (see module docstring).

    Returns the ids of the runs deleted (or, with ``dry_run``, that would be).
    """
    from dagster import DagsterRunStatus, RunsFilter

    finished = [DagsterRunStatus.SUCCESS, DagsterRunStatus.FAILURE, DagsterRunStatus.CANCELED]
    cutoff = dt.datetime.now(dt.timezone.utc) - dt.timedelta(days=float(older_than_days))
    records = instance.get_run_records(filters=RunsFilter(statuses=finished, updated_before=cutoff))
    keep = protected_run_ids(instance) if keep_latest else set()
    doomed = sorted(r.dagster_run.run_id for r in records if r.dagster_run.run_id not in keep)
    if dry_run:
        return doomed
    from dagster._core.storage.event_log.sqlite.sqlite_event_log import SqliteEventLogStorage

    storage = instance.event_log_storage
    for run_id in doomed:
        instance.delete_run(run_id)
        if isinstance(storage, SqliteEventLogStorage):
            shard = Path(storage.path_for_shard(run_id))
            for p in (shard, shard.with_name(shard.name + "-wal"), shard.with_name(shard.name + "-shm")):
                p.unlink(missing_ok=True)
    if vacuum and isinstance(storage, SqliteEventLogStorage):
        import sqlite3

        for name in ("index",):
            db = Path(storage.path_for_shard(name))
            if db.exists():
                with sqlite3.connect(db) as con:
                    con.execute("VACUUM")
    return doomed


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--older-than-days", type=float, required=True,
                    help="delete finished runs last updated more than this many days ago")
    ap.add_argument("--dry-run", action="store_true", help="list the runs, delete nothing")
    ap.add_argument("--vacuum", action="store_true", help="SQLite: compact the index database afterwards")
    ap.add_argument("--no-keep-latest", dest="keep_latest", action="store_false",
                    help="also delete runs holding an asset partition's latest materialisation "
                         "(the partition then looks missing and is rebuilt)")
    args = ap.parse_args(argv)
    if args.older_than_days < 0:
        ap.error("--older-than-days must be >= 0")
    os.environ.setdefault("DAGSTER_HOME", str(REPO / "dagster_home"))
    from assets.registry import open_instance

    instance = open_instance()
    ids = prune_runs(instance, args.older_than_days, dry_run=args.dry_run, vacuum=args.vacuum,
                     keep_latest=args.keep_latest)
    verb = "would delete" if args.dry_run else "deleted"
    print(f"{verb} {len(ids)} run(s) older than {args.older_than_days:g} days")
    for run_id in ids[:50]:
        print(f"  {run_id}")
    if len(ids) > 50:
        print(f"  ... and {len(ids) - 50} more")
    return 0


if __name__ == "__main__":
    sys.exit(main())

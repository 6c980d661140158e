"""Rebuild only what changed: which tiles a rebuild must run, and why.

    python -m assets.rebuild                      # dry run: list the tiles that would run, with reasons
    python -m assets.rebuild --run                # run them (one farm_tile_job run per tile, in process)
    python -m assets.rebuild data_samples/synth_farm/region.yaml --region synth_farm

A tile is rebuilt when, for any of its tile assets (``TILE_ASSET_KEYS``),

* the partition was never materialised (``missing``), or
* Dagster's data-version graph says it is stale (``stale``): its code version differs from the
  one it was built with (code versions derive from the source, ``farm_pipeline/core/versioning.py``),
  an upstream partition was re-materialised since, or an edit source's data version changed.

Edits are observed first (:func:`observe_edits`): the current data version of each edit source
of each tile (the hash of its edits, :func:`farm_pipeline.editing.tile_edits_version`) is
recorded as an ``AssetObservation`` only where it differs from the last one, so an unchanged
edits file writes nothing and an edited field makes exactly its tile's downstream assets stale.
With nothing changed, no tile is selected and the schedule and the sensor launch no run
(``assets/schedules.py``, ``assets/registry.py``).

Region-level assets (road graph, render mosaic, tileset) are stale when one of their tiles was
re-materialised since they were built, for any number of tiles (the tile digests of
``assets/region_state.py``); ``--run`` rebuilds them after the tiles, the dry run lists them.

A new imagery file or region config is not visible to Dagster's data versions (the imagery is
read by an asset, not versioned as a source): ``region_tiles_sensor`` rebuilds every tile of a
region whose config or imagery fingerprint changed since its last tick, and on its first tick
only the tiles that are missing or stale.
"""

from __future__ import annotations

import argparse
import sys

__all__ = ["observe_edits", "tiles_to_rebuild", "changed_tiles", "main"]

_DATA_VERSION_TAG = "dagster/data_version"  # dagster._core.definitions.data_version.DATA_VERSION_TAG


def _asset_graph(defs=None):
    if defs is None:
        from assets.definitions import defs
    return defs.resolve_asset_graph()


def _resolver(instance, asset_graph):
    from dagster._core.asset_graph_view.asset_graph_view import AssetGraphView, TemporalContext
    from dagster._core.definitions.data_version import CachingStaleStatusResolver
    from dagster._time import get_current_datetime

    view = AssetGraphView(temporal_context=TemporalContext(effective_dt=get_current_datetime(), last_event_id=None),
                          instance=instance, asset_graph=asset_graph)
    return CachingStaleStatusResolver(instance=instance, asset_graph=asset_graph, loading_context=view)


def observe_edits(instance, catalog, keys) -> dict[str, list[str]]:
    """Record the edit sources' data versions that changed; return ``{tile key: [source, ...]}``.

    Only tiles of regions the catalog serves are observed; an observation is written only
    where the version differs from the latest recorded one (or none was recorded).
    """
    from dagster import AssetKey, AssetObservation

    from farm_pipeline.core.errors import InputError
    from farm_pipeline.editing import tile_edits_version

    from .edits import SOURCE_PARTS, region_edits

    known = set(catalog.regions())
    cache = {}
    changed: dict[str, list[str]] = {}
    for key in keys:
        if key.split("__", 1)[0] not in known:
            continue
        try:
            cfg, tile = catalog.tile(key)
        except InputError:
            continue
        if cfg.name not in cache:
            cache[cfg.name] = region_edits(cfg)
        for source, parts in SOURCE_PARTS.items():
            version = tile_edits_version(cache[cfg.name], tile, parts)
            rec = instance.get_latest_data_version_record(AssetKey(source), is_source=True, partition_key=key)
            old = None
            if rec is not None:
                ev = rec.event_log_entry.asset_observation or rec.event_log_entry.asset_materialization
                old = (ev.tags or {}).get(_DATA_VERSION_TAG) if ev is not None else None
            if old != version:
                instance.report_runless_asset_event(
                    AssetObservation(asset_key=source, partition=key, tags={_DATA_VERSION_TAG: version}))
                changed.setdefault(key, []).append(source)
    return changed


def tiles_to_rebuild(instance, keys, *, defs=None, asset_graph=None, asset_keys=None) -> dict[str, list[str]]:
    """``{tile key: reasons}`` of the tiles with a tile asset missing or stale (module docstring).

    ``reasons`` are ``"missing: <assets>"`` and/or ``"stale: <assets>"``; tiles with nothing to
    do are left out, so an empty result means a rebuild launches nothing.
    """
    from dagster._core.definitions.data_version import StaleStatus

    if asset_keys is None:
        from assets.definitions import TILE_ASSET_KEYS as asset_keys
    graph = asset_graph if asset_graph is not None else _asset_graph(defs)
    keys = sorted(set(keys))
    materialised = {a: instance.get_materialized_partitions(a) for a in asset_keys}
    resolver = _resolver(instance, graph)
    out: dict[str, list[str]] = {}
    for k in keys:
        missing = [a.to_user_string() for a in asset_keys if k not in materialised[a]]
        stale = [a.to_user_string() for a in asset_keys
                 if k in materialised[a] and resolver.get_status(a, k) == StaleStatus.STALE]
        reasons = []
        if missing:
            reasons.append(f"missing: {', '.join(missing)}")
        if stale:
            reasons.append(f"stale: {', '.join(stale)}")
        if reasons:
            out[k] = reasons
    return out


#: the per-tile cuts of region assets (docs/REGION.md §3): cheap, re-run alone when only they are stale
CUT_ASSETS = ("tile_fields", "tile_roads")


def _only_cuts_stale(reasons: list[str]) -> bool:
    """Whether :func:`tiles_to_rebuild`'s reasons of a tile name stale cut assets and nothing else."""
    names = [n.strip() for r in reasons if r.startswith("stale: ") for n in r[len("stale: "):].split(",")]
    return bool(names) and len(names) == sum(r.count(",") + 1 for r in reasons) and set(names) <= set(CUT_ASSETS)


def changed_tiles(context, regions, keys) -> dict[str, list[str]]:
    """For a schedule or sensor tick: observe the edits, then :func:`tiles_to_rebuild` of ``keys``."""
    graph = None
    try:
        repo = context.repository_def
        graph = repo.asset_graph if repo is not None else None
    except Exception:  # noqa: BLE001 - a context built without a repository (tests): the code location's graph
        graph = None
    observe_edits(context.instance, regions, keys)
    return tiles_to_rebuild(context.instance, keys, asset_graph=graph)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("configs", nargs="*", help="region YAML files (default: $FARM_REGIONS or the bundled samples)")
    ap.add_argument("--region", help="only this region's tiles")
    ap.add_argument("--run", action="store_true", help="run the selected tiles (default: only list them)")
    args = ap.parse_args(argv)
    from assets.run_region import use_regions

    use_regions(args.configs)
    from assets.definitions import RESOURCES, defs
    from assets.registry import open_instance, register_tiles

    catalog = RESOURCES["regions"]
    instance = open_instance()
    keys = register_tiles(instance, catalog, args.region)
    edited = observe_edits(instance, catalog, keys)
    todo = tiles_to_rebuild(instance, keys, defs=defs)
    print(f"{len(todo)} of {len(keys)} tile(s) to rebuild" + ("" if args.run else " (dry run)")
          + (f"; edits observed on {len(edited)} tile(s)" if edited else ""))
    for k, reasons in todo.items():
        print(f"  {k}: {'; '.join(reasons)}")
    if not args.run:
        from assets.region_state import observe_tile_digests, region_assets_to_rebuild

        observe_tile_digests(instance)  # bookkeeping like observe_edits: an unchanged digest writes nothing
        # the region assets as they stand (tiles still to rebuild will make them stale again)
        regional = region_assets_to_rebuild(instance, defs.resolve_asset_graph())
        print(f"{len(regional)} region asset(s) to rebuild (dry run)"
              + "".join(f"\n  {n}: {why}" for n, why in sorted(regional.items())))
        return 0
    if not todo:
        from assets.run_region import build_region_assets

        return 0 if build_region_assets(instance) else 1
    failed = _run_tiles(defs, instance, todo)
    from assets.run_region import build_region_assets

    ok = build_region_assets(instance)
    # region_fields / region_road_graph changed: the tiles' cuts (tile_fields, tile_roads) are stale;
    # re-cut them (cheap), then run in full only the tiles whose cut changed (their strands etc. are now stale)
    again = tiles_to_rebuild(instance, keys, defs=defs)
    cut_only = [k for k, r in again.items() if _only_cuts_stale(r)]
    if cut_only:
        from dagster import AssetKey

        failed += _run_tiles(defs, instance, cut_only, selection=[AssetKey(c) for c in CUT_ASSETS], label="re-cut")
        again = tiles_to_rebuild(instance, keys, defs=defs)
    if again:
        print(f"{len(again)} tile(s) whose region field decisions changed")
        failed += _run_tiles(defs, instance, again)
        ok = build_region_assets(instance) and ok
    return 1 if failed or not ok else 0


def _run_tiles(defs, instance, keys, selection=None, label="") -> int:
    """farm_tile_job (or ``selection`` of it) of each tile, in process; returns how many failed."""
    from assets.registry import TILE_JOB_NAME

    job = defs.resolve_job_def(TILE_JOB_NAME)
    failed = 0
    for k in keys:
        res = job.execute_in_process(partition_key=k, instance=instance, raise_on_error=False,
                                     tags={"farm/trigger": "rebuild"}, asset_selection=selection,
                                     run_config={"loggers": {"console": {"config": {"log_level": "WARNING"}}}})
        print(f"  {k}{' ' + label if label else ''}: {'ok' if res.success else 'FAILED'}")
        failed += not res.success
    return failed


if __name__ == "__main__":
    sys.exit(main())

"""Region-level staleness for regions of any size (issue 18, item 6).

Region-level assets (``region_road_graph``, ``region_render``, ``region_tileset``,
``fidelity_summary``) are unpartitioned and read per-tile artifacts.  Dagster's data-version
graph does not follow a dependency edge from an unpartitioned asset to a partitioned one with
more than 100 partitions (``SKIP_PARTITION_DATA_VERSION_DEPENDENCY_THRESHOLD`` in
``dagster._core.definitions.data_version``): beyond 100 tiles a region asset would never show
stale, whatever the tiles did.

So each per-tile asset that a region asset reads has a **tile digest**: an observable source
asset ``tiles_digest/<asset>`` whose data version is the hash of the latest materialisation
storage id of every registered tile partition of that asset (one SQL query per asset,
``get_latest_storage_id_by_partition``).  A region asset
depends on the digests of what it reads (:func:`region_deps`), so it is stale exactly when one
of its tiles was re-materialised (or added, or removed) since it was built, for any number of
tiles.  The storage id, not the tile's data version, is hashed because a tile re-run on new
imagery keeps its data version (imagery is read, not versioned, see ``assets/rebuild.py``): a
re-materialised tile is taken as changed, and the region assets only re-read small files.

The digests are observed (:func:`observe_tile_digests`) by ``run_region`` after its tiles and by
``python -m assets.rebuild``, which then rebuild the stale or missing region assets
(:func:`region_assets_to_rebuild`); in the UI "Observe sources" does the same.
"""

from __future__ import annotations

import hashlib

from dagster import (
    AssetKey,
    AssetObservation,
    AssetSpec,
    DagsterEventType,
    DataVersion,
    ObserveResult,
    multi_observable_source_asset,
)

from farm_pipeline.core.tiles import KEY_RE

from .partitions import TILES
from .rebuild import _DATA_VERSION_TAG

__all__ = ["TRACKED", "DIGEST_PREFIX", "region_deps", "tile_digest", "observe_tile_digests",
           "region_assets_to_rebuild", "tiles_digest"]

#: per-tile assets read by a region-level asset (each has a ``tiles_digest/<name>`` source)
TRACKED = ("road_nodes", "road_edges", "topdown_render", "tile_lod", "fidelity_metrics",
           "layer_masks", "field_subcategories", "orientation_map", "field_layout_edits")
#: of those, the observable sources (their digest follows their latest observation per tile)
SOURCES = ("field_layout_edits",)
DIGEST_PREFIX = "tiles_digest"


def digest_key(name: str) -> AssetKey:
    return AssetKey([DIGEST_PREFIX, name])


def region_deps(*names: str) -> list[AssetKey]:
    """``deps=`` of a region asset that reads the per-tile assets ``names``: the assets and their digests."""
    unknown = [n for n in names if n not in TRACKED]
    if unknown:
        raise ValueError(f"no tile digest for {unknown}: add them to assets.region_state.TRACKED")
    return [AssetKey(n) for n in names] + [digest_key(n) for n in names]


def tile_digest(instance, name: str, keys=None) -> tuple[str, int]:
    """``(digest, tiles)`` of the per-tile asset ``name`` over the registered tile partitions.

    ``digest`` is the SHA-256 (first 16 hex digits) of the sorted ``key<TAB>storage id`` lines of
    the tiles that have a materialisation (an observation, for the edit sources: one is written
    only when a tile's edits changed, ``assets/rebuild.py: observe_edits``); ``tiles`` their number.  ``keys``: the partitions to
    cover (default: every registered plain tile key).
    """
    if keys is None:
        keys = instance.get_dynamic_partitions(TILES)
    wanted = {k for k in keys if KEY_RE.fullmatch(k)}
    kind = DagsterEventType.ASSET_OBSERVATION if name in SOURCES else DagsterEventType.ASSET_MATERIALIZATION
    latest = instance.get_latest_storage_id_by_partition(AssetKey(name), kind)
    h = hashlib.sha256()
    n = 0
    for k in sorted(wanted.intersection(latest)):
        h.update(f"{k}\t{latest[k]}\n".encode())
        n += 1
    return h.hexdigest()[:16], n


@multi_observable_source_asset(
    specs=[AssetSpec(digest_key(n), group_name="region",
                     description=f"Digest of the latest materialisation of every tile of {n} (region-level "
                                 f"staleness beyond Dagster's 100-partition limit; assets/region_state.py).")
           for n in TRACKED],
    can_subset=True,
)
def tiles_digest(context):
    for key in context.selected_asset_keys:
        d, n = tile_digest(context.instance, key.path[-1])
        yield ObserveResult(asset_key=key, data_version=DataVersion(d), metadata={"tiles": n})


def _latest_observed(instance, key: AssetKey):
    rec = instance.get_latest_data_version_record(key, is_source=True)
    if rec is None:
        return None
    ev = rec.event_log_entry.asset_observation or rec.event_log_entry.asset_materialization
    return (ev.tags or {}).get(_DATA_VERSION_TAG) if ev is not None else None


def observe_tile_digests(instance, keys=None) -> list[str]:
    """Record the tile digests that changed since their last observation; return their asset names.

    An unchanged digest writes nothing, so a rebuild with nothing changed leaves the region
    assets fresh.
    """
    changed = []
    for n in TRACKED:
        d, tiles = tile_digest(instance, n, keys)
        if _latest_observed(instance, digest_key(n)) != d:
            instance.report_runless_asset_event(
                AssetObservation(asset_key=digest_key(n), tags={_DATA_VERSION_TAG: d}, metadata={"tiles": tiles}))
            changed.append(n)
    return changed


def region_asset_keys(asset_graph) -> list[AssetKey]:
    """Materialisable unpartitioned assets that depend on a tile digest (the region-level assets)."""
    out = []
    for node in asset_graph.asset_nodes:
        if not node.is_materializable or node.partitions_def is not None:
            continue
        if any(p.path[0] == DIGEST_PREFIX for p in node.parent_keys):
            out.append(node.key)
    return sorted(out, key=lambda k: k.to_user_string())


def region_assets_to_rebuild(instance, asset_graph, *, include=None) -> dict[str, str]:
    """``{region asset: "missing" | "stale"}`` after :func:`observe_tile_digests`.

    ``include``: only these asset names (e.g. leave ``fidelity_summary`` out when nothing was
    evaluated).
    """
    from dagster._core.definitions.data_version import StaleStatus

    from .rebuild import _resolver

    resolver = _resolver(instance, asset_graph)
    out = {}
    for key in region_asset_keys(asset_graph):
        name = key.to_user_string()
        if include is not None and name not in include:
            continue
        if instance.get_latest_materialization_event(key) is None:
            out[name] = "missing"
        elif resolver.get_status(key) == StaleStatus.STALE:
            out[name] = "stale"
    return out


ASSETS = [tiles_digest]

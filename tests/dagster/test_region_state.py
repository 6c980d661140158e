"""Region-level staleness beyond Dagster's 100-partition limit (assets/region_state.py).

A region asset that depends on a tile-partitioned asset only is never stale once the region has
more than 100 tiles (Dagster skips that edge); with the tile digests it is stale exactly when a
tile was re-materialised, and fresh when nothing changed.
"""

from dagster import (
    AssetKey,
    AssetMaterialization,
    DagsterInstance,
    Definitions,
    DynamicPartitionsDefinition,
    asset,
    materialize,
)
from dagster._core.definitions.data_version import StaleStatus

from assets.partitions import TILES
from assets.region_state import (
    TRACKED,
    observe_tile_digests,
    region_asset_keys,
    region_assets_to_rebuild,
    region_deps,
    tile_digest,
    tiles_digest,
)

N_TILES = 150  # more than dagster's SKIP_PARTITION_DATA_VERSION_DEPENDENCY_THRESHOLD (100)
KEYS = [f"big__c{c:03d}_r{r:03d}" for r in range(10) for c in range(15)]

parts = DynamicPartitionsDefinition(name=TILES)


@asset(partitions_def=parts, name="road_nodes", code_version="1")
def fake_road_nodes():
    return 1


@asset(deps=region_deps("road_nodes"), code_version="1")
def region_with_digest():
    return 1


@asset(deps=[AssetKey("road_nodes")], code_version="1")
def region_plain():
    return 1


def _defs():
    return Definitions(assets=[fake_road_nodes, region_with_digest, region_plain, tiles_digest])


def _status(instance, graph, key):
    from assets.rebuild import _resolver

    return _resolver(instance, graph).get_status(AssetKey(key))


def _touch(instance, keys):
    for k in keys:
        instance.report_runless_asset_event(AssetMaterialization(asset_key="road_nodes", partition=k))


def test_region_asset_goes_stale_beyond_100_tiles_and_only_when_a_tile_changed(tmp_path):
    assert len(KEYS) == N_TILES
    inst = DagsterInstance.local_temp(str(tmp_path))
    try:
        inst.add_dynamic_partitions(TILES, KEYS + ["not-a-tile-key"])
        defs = _defs()
        graph = defs.resolve_asset_graph()
        _touch(inst, KEYS)

        d0, n0 = tile_digest(inst, "road_nodes")
        assert n0 == N_TILES
        assert "road_nodes" in observe_tile_digests(inst)
        assert observe_tile_digests(inst) == []  # unchanged: nothing written
        res = materialize([region_with_digest, region_plain], instance=inst,
                          resources={}, selection=[region_with_digest, region_plain])
        assert res.success
        assert _status(inst, graph, "region_with_digest") == StaleStatus.FRESH
        assert _status(inst, graph, "region_plain") == StaleStatus.FRESH

        # nothing changed: no observation, both fresh
        assert observe_tile_digests(inst) == []
        assert _status(inst, graph, "region_with_digest") == StaleStatus.FRESH

        # one tile of 150 re-materialised
        _touch(inst, [KEYS[77]])
        d1, n1 = tile_digest(inst, "road_nodes")
        assert d1 != d0 and n1 == N_TILES
        assert observe_tile_digests(inst) == ["road_nodes"]
        # Dagster alone does not see it (the edge to >100 partitions is skipped) ...
        assert _status(inst, graph, "region_plain") == StaleStatus.FRESH
        # ... the digest does
        assert _status(inst, graph, "region_with_digest") == StaleStatus.STALE
        assert region_assets_to_rebuild(inst, graph) == {"region_with_digest": "stale"}

        # rebuilt: fresh again
        assert materialize([region_with_digest], instance=inst, selection=[region_with_digest],
                           resources={}).success
        assert _status(inst, graph, "region_with_digest") == StaleStatus.FRESH
        assert region_assets_to_rebuild(inst, graph) == {}

        # a new tile registered and built changes the digest too
        inst.add_dynamic_partitions(TILES, ["big__c015_r000"])
        _touch(inst, ["big__c015_r000"])
        assert observe_tile_digests(inst) == ["road_nodes"]
        assert region_assets_to_rebuild(inst, graph) == {"region_with_digest": "stale"}
    finally:
        inst.dispose()


def test_every_region_asset_of_the_code_location_reads_its_tiles_through_digests():
    from assets.definitions import defs

    graph = defs.resolve_asset_graph()
    region = region_asset_keys(graph)
    names = sorted(k.to_user_string() for k in region)
    assert names == ["fidelity_summary", "region_fields", "region_render", "region_road_graph", "region_tileset"]
    for node in graph.asset_nodes:
        if not node.is_materializable or node.partitions_def is not None:
            continue
        tile_parents = [p for p in node.parent_keys
                        if graph.has(p) and graph.get(p).partitions_def is not None and p.path[0] != "tiles_digest"]
        for p in tile_parents:
            # each per-tile input of an unpartitioned asset has its digest beside it
            assert p.to_user_string() in TRACKED, (node.key, p)
            assert AssetKey(["tiles_digest", p.to_user_string()]) in node.parent_keys, (node.key, p)


def test_region_deps_refuses_an_untracked_asset():
    import pytest

    with pytest.raises(ValueError, match="no tile digest"):
        region_deps("strands")

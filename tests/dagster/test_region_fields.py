"""Region-wide fields through Dagster (issue 16, docs/REGION.md §3, §5, §7): a 3 x 1-tile synthetic
region; region_fields merges the fields across the seams, each tile's tile_fields cut has a
data version = hash of the cut, so

* a new tile re-runs no field asset of a tile it shares no field with;
* an edit of a field spanning two tiles makes stale the field assets of exactly those two tiles
  (the cut assets run everywhere and are cheap), and the edit applies to both parts;
* the rows of every crossing field are the same lines on both sides of the seam.
"""

import json

import numpy as np
import pytest
import yaml
from dagster import AssetKey, AssetSelection, DagsterInstance, materialize
from dagster._core.definitions.data_version import StaleStatus
from dagster._core.definitions.observe import observe
from dagster._utils.test.data_versions import get_stale_status_resolver

from assets import region as region_assets
from assets.definitions import ASSETS
from assets.edits import EDIT_SOURCES
from assets.partitions import TILES, tiles_partitions
from farm_pipeline.io.raster import read_geoparquet
from resources import FarmArtifactIOManager, RegionCatalog
from resources.models import ModelWeights

from tests.dagster.test_assets_region import _crop_rows

pytestmark = pytest.mark.slow

#: the per-tile assets after the cut (what an edit must not re-run where the cut is unchanged)
PHASE_C = ["tile_fields", "strands", "vitality_map", "crop_instances"]
EXPENSIVE = ["strands", "vitality_map", "crop_instances"]
C0, C1, C2 = "seam3__c000_r000", "seam3__c001_r000", "seam3__c002_r000"


@pytest.fixture(scope="module")
def env(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("region3x1")
    write_synthetic_region(d, name="seam3", seed=5, size_m=384, pixel_size=1.0, tile_size_m=128, halo_m=16)
    for f in ("image.tif", "dem.tif"):  # the top row of tiles: 3 x 1
        _crop_rows(d / f, 128)
    (d / "edits.yaml").write_text("version: 1\n")
    cfg = yaml.safe_load((d / "region.yaml").read_text())
    cfg["edits"] = "edits.yaml"
    (d / "region.yaml").write_text(yaml.safe_dump(cfg))
    catalog = RegionCatalog(region_configs=[str(d / "region.yaml")])
    assert catalog.tile_keys() == [C0, C1, C2]
    inst = DagsterInstance.ephemeral()
    art = d / "art"
    res = {"regions": catalog, "io_manager": FarmArtifactIOManager(root=str(art)), "models": ModelWeights()}
    part = {k for a in ASSETS if getattr(a, "partitions_def", None) == tiles_partitions
            and getattr(a, "is_materializable", False) for k in a.keys}
    phase_a = (AssetSelection.assets(*PHASE_C).upstream() - AssetSelection.assets(*PHASE_C)) \
        & AssetSelection.assets(*part)
    return {"dir": d, "inst": inst, "res": res, "art": art, "phase_a": phase_a}


def _run(env, selection, keys):
    for k in keys:
        assert materialize(ASSETS, selection=selection, partition_key=k, instance=env["inst"],
                           resources=env["res"]).success


def _region(env):
    assert materialize([region_assets.region_fields], instance=env["inst"], resources=env["res"]).success
    import pandas as pd

    return pd.read_parquet(env["art"] / "region_fields" / "seam3.parquet")


def _stale(env, keys, names=EXPENSIVE) -> dict:
    r = get_stale_status_resolver(env["inst"], ASSETS)
    return {k: sorted(n for n in names if r.get_status(AssetKey(n), k) == StaleStatus.STALE) for k in keys}


def _tiles_of(table, rid) -> set:
    return set(table.loc[(table["region_field_id"] == rid) & (table["core_px"] > 0), "tile"])


def test_new_tile_and_edit_of_a_field_spanning_two_tiles_re_run_only_those_tiles(env):
    inst = env["inst"]
    # 1. two tiles: phase A, region_fields, phase C
    inst.add_dynamic_partitions(TILES, [C1, C2])
    observe(EDIT_SOURCES, instance=inst, resources=env["res"])
    _run(env, env["phase_a"], [C1, C2])
    _region(env)
    _run(env, PHASE_C, [C1, C2])
    assert _stale(env, [C1, C2]) == {C1: [], C2: []}

    # 2. a new tile C0 (left of C1): its phase A, region_fields, the cuts of every tile
    inst.add_dynamic_partitions(TILES, [C0])
    observe(EDIT_SOURCES, instance=inst, resources=env["res"])
    _run(env, env["phase_a"], [C0])
    table = _region(env)
    _run(env, ["tile_fields"], [C0, C1, C2])
    shared = {k for rid in table.loc[table["crossing"] & (table["tile"] == C0), "region_field_id"]
              for k in _tiles_of(table, rid)} - {C0}
    st = _stale(env, [C1, C2])
    assert C2 not in shared and st[C2] == []  # a tile sharing no field with the new one runs nothing
    assert st[C1] == (sorted(EXPENSIVE) if C1 in shared else [])
    _run(env, PHASE_C[1:], [C0] + sorted(shared))
    assert _stale(env, [C0, C1, C2]) == {C0: [], C1: [], C2: []}

    # 3. edit a field spanning exactly C0 and C1 (by C0's id): re-runs the field assets of C0 and C1 only
    cross = table[table["crossing"]]
    pick = [rid for rid in sorted(cross["region_field_id"].unique()) if _tiles_of(table, rid) == {C0, C1}]
    assert pick, "the synthetic region has a field crossing the C0 | C1 seam only"
    rid = pick[0]
    fid0 = int(cross.loc[(cross["region_field_id"] == rid) & (cross["tile"] == C0), "field_id"].iloc[0])
    fid1 = int(cross.loc[(cross["region_field_id"] == rid) & (cross["tile"] == C1), "field_id"].iloc[0])
    before = {k: read_geoparquet(env["art"] / "strands" / f"{k}.parquet") for k in (C0, C1, C2)}
    (env["dir"] / "edits.yaml").write_text(yaml.safe_dump(
        {"version": 1, "fields": [{"tile": C0, "field_id": fid0, "row_spacing_m": 2.5}]}))
    observe(EDIT_SOURCES, instance=inst, resources=env["res"])
    # no phase-A asset reads the layout part of an edit
    phase_a_names = [k.to_user_string() for k in env["phase_a"].resolve(ASSETS)]
    assert _stale(env, [C0, C1, C2], phase_a_names) == {C0: [], C1: [], C2: []}
    table2 = _region(env)
    assert set(table2.loc[table2["region_field_id"] == rid, "edit"]) == {json.dumps({"row_spacing_m": 2.5})}
    _run(env, ["tile_fields"], [C0, C1, C2])
    st = _stale(env, [C0, C1, C2])
    assert st[C2] == [] and st[C0] and st[C1], st
    _run(env, PHASE_C[1:], [k for k, v in st.items() if v])
    assert _stale(env, [C0, C1, C2]) == {C0: [], C1: [], C2: []}
    after = {k: read_geoparquet(env["art"] / "strands" / f"{k}.parquet") for k in (C0, C1, C2)}
    for k, f in ((C0, fid0), (C1, fid1)):  # the edit applies to both parts of the field
        sp = after[k].loc[(after[k]["field_id"] == f) & (after[k]["kind"] == "dense"), "spacing_m"]
        assert len(sp) and np.allclose(sp, sp.iloc[0]) and sp.iloc[0] > 2.0
        assert sp.iloc[0] != before[k].loc[before[k]["field_id"] == f, "spacing_m"].iloc[0]
    assert after[C2].equals(before[C2])

    # 4. rows of every crossing field end on the seams at the same points in both tiles
    ox = _region_origin_x(env)
    twins = []
    for a, b, x in ((C0, C1, 128.0), (C1, C2, 256.0)):
        seam = ox + x
        ends = {}
        for k in (a, b):
            tf = read_geoparquet(env["art"] / "tile_fields" / f"{k}.parquet")
            rid_of = dict(zip(tf["field_id"], tf["region_field_id"]))
            cr = set(tf.loc[tf["crossing"], "field_id"])
            s = after[k][(after[k]["kind"] == "dense") & after[k]["field_id"].isin(cr)]
            ends[k] = [(rid_of[f], p[1]) for f, g in zip(s["field_id"], s.geometry)
                       for p in (g.coords[0], g.coords[-1]) if abs(p[0] - seam) < 1e-6]
        for u, v in ((a, b), (b, a)):
            twins += [any(r2 == r and abs(y2 - y) < 1e-6 for r2, y2 in ends[v]) for r, y in ends[u]]
    # (nearly) every row end on a seam has its twin across it, to 1e-6 m (per-tile rows: almost
    # none, their phases differ); a row without one grazes the field's outline where the two
    # tiles' segmentations disagree by a pixel about where the field ends
    assert len(twins) >= 10 and np.mean(twins) >= 0.9, (len(twins), np.mean(twins))


def _region_origin_x(env):
    cfg, tile = env["res"]["regions"].tile(C0)
    return tile.core_bounds[0]


def test_edit_cli_rebuild_reaches_every_part_of_a_crossing_field(env):
    """``assets.edit_cli`` rebuild of an edit given on one part of a field crossing a seam: the
    region step runs (region_fields, the cuts) and the other part's strands get the edit too;
    a tile sharing no part of the field is left alone."""
    from assets.definitions import TILE_ASSET_KEYS, build_defs
    from assets.edit_cli import rebuild

    inst = env["inst"]
    keys = [C0, C1, C2]
    inst.add_dynamic_partitions(TILES, [k for k in keys if not inst.has_dynamic_partition(TILES, k)])
    observe(EDIT_SOURCES, instance=inst, resources=env["res"])
    product = [k for k in TILE_ASSET_KEYS]
    phase_c = AssetSelection.assets("tile_fields", "tile_roads").downstream() & AssetSelection.assets(*product)
    phase_a = AssetSelection.assets(*product) - phase_c
    _run(env, phase_a, keys)
    assert materialize([region_assets.region_fields, region_assets.region_road_graph], instance=inst,
                       resources=env["res"]).success
    _run(env, phase_c, keys)
    table = _region(env)
    cross = table[table["crossing"]]
    rid = [r for r in sorted(cross["region_field_id"].unique()) if _tiles_of(table, r) == {C0, C1}][0]
    fid = {k: int(cross.loc[(cross["region_field_id"] == rid) & (cross["tile"] == k), "field_id"].iloc[0])
           for k in (C0, C1)}
    before = {k: read_geoparquet(env["art"] / "strands" / f"{k}.parquet") for k in keys}
    (env["dir"] / "edits.yaml").write_text(yaml.safe_dump(
        {"version": 1, "fields": [{"tile": C1, "field_id": fid[C1], "row_spacing_m": 3.0}]}))
    defs = build_defs(**env["res"])
    assert rebuild("seam3", {C1: ["field_layout_edits"]}, scene_only=True, defs=defs, instance=inst) == 0
    for k in (C0, C1):  # C0 was not touched by the edit itself: it gets it through the region step
        st = read_geoparquet(env["art"] / "strands" / f"{k}.parquet")
        sp = st.loc[(st["field_id"] == fid[k]) & (st["kind"] == "dense"), "spacing_m"]
        assert len(sp) and np.allclose(sp, sp.iloc[0]) and sp.iloc[0] >= 3.0 - 1e-6, (k, sp.head())
        b = before[k]
        assert sp.iloc[0] != b.loc[(b["field_id"] == fid[k]) & (b["kind"] == "dense"), "spacing_m"].iloc[0]
    assert read_geoparquet(env["art"] / "strands" / f"{C2}.parquet").equals(before[C2])

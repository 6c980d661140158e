"""Region road graph stitched across tile seams (issue 16, point 4): farm_pipeline.environment.road_region."""

import geopandas as gpd
import networkx as nx
import numpy as np
import pytest
from shapely.geometry import LineString, Point, box

from farm_pipeline.environment import road_region as rr
from farm_pipeline.environment import roads

TS, HALO = 128.0, 16.0
CORES = {"t__c000_r000": (0.0, 0.0, TS, TS), "t__c001_r000": (TS, 0.0, 2 * TS, TS)}
SEAM_X = TS
JUNCTION = (SEAM_X + 0.4, 60.0)  # a junction sitting on the seam
TRUTH = [LineString([(0.0, 60.0), JUNCTION, (2 * TS, 64.0)]),          # crosses the seam
         LineString([JUNCTION, (SEAM_X + 40.0, 95.0)]),                 # leaves the seam junction
         LineString([(20.0, 100.0), (SEAM_X - 5.0, 110.0), (2 * TS, 112.0)])]  # crosses again, far from it


def _tile_graph(key, step, phase, jitter, rng):
    """What a tile's road extraction gives: nodes every ``step`` m along the truth over tile +
    halo (phase and position noise differ per tile), then the edges anchored in the core."""
    x0, y0, x1, y1 = CORES[key]
    halo = box(x0 - HALO, y0 - HALO, x1 + HALO, y1 + HALO)
    pts, kinds, rows = [], [], []

    def node(p, kind="Linear"):
        for i, q in enumerate(pts):
            if np.hypot(p[0] - q[0], p[1] - q[1]) < 1e-6:
                if kind == "Junction":
                    kinds[i] = kind
                return i
        pts.append(p)
        kinds.append(kind)
        return len(pts) - 1

    jx, jy = JUNCTION[0] + rng.normal(0, jitter), JUNCTION[1] + rng.normal(0, jitter)
    for rid, line in enumerate(TRUTH):
        part = line.intersection(halo)
        if part.is_empty:
            continue
        ds = np.r_[0.0, np.arange(phase, part.length, step), part.length]
        ds = np.unique(np.concatenate([ds, [part.project(Point(JUNCTION))] if part.distance(Point(JUNCTION)) < 1e-6
                                       else []]))
        ids = []
        for d in ds:
            p = part.interpolate(d)
            if np.hypot(p.x - JUNCTION[0], p.y - JUNCTION[1]) < 1e-6:
                ids.append(node((jx, jy), "Junction"))
            else:
                ids.append(node((p.x + rng.normal(0, jitter), p.y + rng.normal(0, jitter))))
        for u, v in zip(ids[:-1], ids[1:]):
            if u != v:
                rows.append((u, v, rid))
    nodes = gpd.GeoDataFrame({"node_id": np.arange(len(pts)), "type": kinds, "tangent_x": 1.0, "tangent_y": 0.0},
                             geometry=[Point(p) for p in pts], crs="EPSG:32615")
    edges = gpd.GeoDataFrame({"edge_id": np.arange(len(rows)), "u": [r[0] for r in rows], "v": [r[1] for r in rows],
                              "road_id": [r[2] for r in rows], "width_m": 5.0, "source": "detected",
                              "surface": ["paved" if r[2] == 2 else "earth" for r in rows]},
                             geometry=[LineString([pts[r[0]], pts[r[1]]]) for r in rows], crs="EPSG:32615")
    n, e = roads.keep_in_bounds(nodes, edges, CORES[key])
    return rr.TileRoads(key, CORES[key], n, e)


def _tiles(step, jitter, seed=0):
    rng = np.random.default_rng(seed)
    return [_tile_graph(k, step, phase=3.7 * (i + 1) % step, jitter=jitter, rng=rng) for i, k in enumerate(CORES)]


def _seams():
    return rr.interior_seams(list(CORES.values()))


@pytest.mark.parametrize("step,jitter", [(10.0, 0.3), (23.0, 0.5), (300.0, 0.2)])
def test_stitched_graph_is_connected_without_seam_breaks(step, jitter):
    tiles = _tiles(step, jitter)
    nodes, edges, info = rr.stitch_road_graphs(tiles)
    assert rr.seam_breaks(nodes, edges, _seams(), truth=TRUTH) == 0, info
    G = roads.to_networkx(nodes, edges)
    assert nx.number_connected_components(G) == 2  # the two truth road systems
    # one junction on the seam, no duplicated ribbon: the drawn length matches the truth's
    near = nodes[nodes.geometry.distance(Point(JUNCTION)) < 3.0]
    assert (near["type"] == "Junction").sum() == 1, near
    truth_len = sum(t.length for t in TRUTH)
    assert edges.geometry.length.sum() == pytest.approx(truth_len, rel=0.02)
    # a road crossing the seam (away from a junction) is one road id on both sides
    on = edges[edges.geometry.distance(TRUTH[2]) < 1.5]
    assert on["road_id"].nunique() == 1 and set(on["tile"]) == set(CORES)
    # per-tile attributes are carried (a seam join takes those of the edge it continues)
    assert (on["surface"] == "paved").all() and (edges["source"] == "detected").all()
    assert set(edges["stitch"]) <= {"tile", "seam_join"}
    assert set(nodes.columns) >= set(rr.REGION_NODE_COLUMNS) and set(edges.columns) >= set(rr.REGION_EDGE_COLUMNS)
    assert nodes["node_id"].is_unique and edges["edge_id"].is_unique
    assert set(edges["u"]).union(edges["v"]) <= set(nodes["node_id"])


def test_unstitched_tiles_do_break_at_the_seam():
    tiles = _tiles(23.0, 0.5)
    n = gpd.GeoDataFrame(gpd.pd.concat([t.nodes.assign(node_id=t.nodes.node_id + 1000 * i) for i, t in enumerate(tiles)]))
    e = gpd.GeoDataFrame(gpd.pd.concat([t.edges.assign(u=t.edges.u + 1000 * i, v=t.edges.v + 1000 * i)
                                        for i, t in enumerate(tiles)]))
    assert rr.seam_breaks(n, e, _seams(), tol_m=3.0, truth=TRUTH) + \
        rr.seam_breaks(n, e, _seams(), tol_m=12.0, truth=TRUTH) > 0


def test_ids_are_stable_and_output_deterministic():
    a = rr.stitch_road_graphs(_tiles(23.0, 0.5))
    b = rr.stitch_road_graphs(list(reversed(_tiles(23.0, 0.5))))
    assert a[0].equals(b[0]) and a[1].equals(b[1])
    # a change in tile c001 leaves the ids of tile c000's interior nodes alone
    t0, _ = _tiles(23.0, 0.5)
    _, t1 = _tiles(23.0, 0.5, seed=7)
    c = rr.stitch_road_graphs([t0, t1])
    own = lambda nd: set(nd.loc[(nd["tile"] == "t__c000_r000") & (nd.geometry.x < SEAM_X - 5), "node_id"])
    assert own(a[0]) == own(c[0]) and own(a[0])
    assert rr.tile_code("t__c001_r000") == 1 and rr.tile_code("t__c000_r002") == 2 << 16


def test_empty_and_single_tile():
    nodes, edges, info = rr.stitch_road_graphs([])
    assert len(nodes) == 0 and len(edges) == 0
    t = _tiles(10.0, 0.0)[0]
    nodes, edges, _ = rr.stitch_road_graphs([t])
    assert len(edges) > 0 and edges.geometry.apply(lambda g: box(*CORES[t.key]).buffer(1e-6).covers(g)).all()


def test_tile_cuts_share_the_crossing_road_and_draw_it_once():
    """tile_roads: each tile's cut holds the region edges reaching into its tile + halo; the two
    cuts agree on the edges along the seam, and clipped to the cores (what the scene draws) the
    crossing road is drawn once: no gap, no overlap."""
    import shapely

    nodes, edges, _ = rr.stitch_road_graphs(_tiles(23.0, 0.5))
    cuts = {}
    for k, (x0, y0, x1, y1) in CORES.items():
        cuts[k] = rr.tile_cut(edges, (x0 - HALO, y0 - HALO, x1 + HALO, y1 + HALO))
        assert cuts[k]["edge_id"].is_monotonic_increasing
    a, b = cuts.values()
    seam_band = box(SEAM_X - HALO, -HALO, SEAM_X + HALO, TS + HALO)
    near = lambda c: set(c.loc[c.geometry.intersects(seam_band), "edge_id"])
    assert near(a) == near(b) == set(edges.loc[edges.geometry.intersects(seam_band), "edge_id"])
    assert set(a["tile"]) == set(b["tile"]) == set(CORES)  # each cut holds the neighbour's edges too
    drawn = [shapely.clip_by_rect(np.asarray(cuts[k].geometry.values), *CORES[k]) for k in CORES]
    on = [shapely.union_all([g for g in d if not g.is_empty]).intersection(TRUTH[2].buffer(1.5)) for d in drawn]
    assert on[0].length + on[1].length == pytest.approx(TRUTH[2].length, rel=0.02)
    assert on[0].intersection(on[1]).length < 1e-6
    assert rr.tile_cut(edges.iloc[:0], (0, 0, 1, 1)).empty


def test_neighbour_keys():
    assert rr.neighbour_keys("t__c000_r000") == ["t__c000_r000", "t__c000_r001", "t__c001_r000", "t__c001_r001"]
    assert len(rr.neighbour_keys("t__c005_r007")) == 9 and "t__c004_r006" in rr.neighbour_keys("t__c005_r007")


def test_overlapping_tiles_are_refused_naming_them():
    """Tiles of two regions whose tiles overlap (or a tile twice) given to one stitch: a clear
    InputError naming the tiles, never a crash in the merge."""
    from farm_pipeline.core.errors import InputError

    a, b = _tiles(23.0, 0.5)
    other = rr.TileRoads("u__c000_r000", (TS / 2, 0.0, TS / 2 + TS, TS), b.nodes, b.edges)
    with pytest.raises(InputError, match="overlaps") as ei:
        rr.stitch_road_graphs([a, b, other])
    assert "u__c000_r000" in str(ei.value) and "t__c00" in str(ei.value)


def test_a_hole_between_tiles_leaves_the_road_open_and_is_no_seam():
    """Imagery with a hole between tiles (the middle tile of three missing): the outer tiles share
    no seam, nothing is joined across the hole, and the stitch does not fail."""
    a, b = _tiles(23.0, 0.5)
    far = rr.TileRoads("t__c002_r000", (2 * TS, 0.0, 3 * TS, TS),
                       b.nodes.assign(geometry=b.nodes.geometry.translate(TS)),
                       b.edges.assign(geometry=b.edges.geometry.translate(TS)))
    nodes, edges, info = rr.stitch_road_graphs([a, far])
    assert info["snapped"] == 0 and info["joined"] == 0
    assert rr.interior_seams([a.core_bounds, far.core_bounds]).is_empty
    assert rr.seam_breaks(nodes, edges, rr.interior_seams([a.core_bounds, far.core_bounds]), truth=TRUTH) == 0
    assert set(edges["tile"]) == {"t__c000_r000", "t__c002_r000"}


def test_a_road_across_a_seam_gets_one_width_and_one_surface():
    """Each tile measures its own half of a road: tile 1 calls road 2 gravel and 5 m wide, tile 0
    paved and 7 m (tile 0's half is longer). The stitched road is one width and one surface."""
    a, b = _tiles(23.0, 0.5)
    on_a = a.edges.geometry.distance(TRUTH[2]) < 1.5
    a.edges.loc[on_a, "width_m"] = 7.0
    on_b = b.edges.geometry.distance(TRUTH[2]) < 1.5
    b.edges.loc[on_b, "surface"] = "gravel"
    b.edges.loc[on_b, "width_m"] = 5.0
    nodes, edges, info = rr.stitch_road_graphs([a, b])
    road = edges[edges.geometry.distance(TRUTH[2]) < 1.5]
    assert set(road["tile"]) == set(CORES) and road["road_id"].nunique() == 1
    la = road.loc[road["tile"] == "t__c000_r000"].geometry.length.sum()
    lb = road.loc[road["tile"] == "t__c001_r000"].geometry.length.sum()
    assert set(road["surface"]) == {"paved" if la > lb else "gravel"}
    assert set(road["width_m"]) == {7.0 if la > lb else 5.0} and info["roads_harmonised"] >= 1

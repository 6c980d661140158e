"""Road vectors as an input (issue 21): OSM / GeoJSON / GeoParquet reading, bad inputs, the
merge with the roads detected in the image, and the road surface from the image."""

from __future__ import annotations

import json

import cv2
import geopandas as gpd
import numpy as np
import pytest
from affine import Affine
from pyproj import Transformer
from shapely.geometry import LineString

from farm_pipeline.core.context import TileContext
from farm_pipeline.core.config import region_from_dict
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.environment import roads as R
from farm_pipeline.io import vectors as V

pytestmark = pytest.mark.unit

CRS = "EPSG:32614"
X0, Y0 = 500000.0, 4300000.0  # top-left corner of the 300 m test tile
TF = Affine(1.0, 0, X0, 0, -1.0, Y0)
BOUNDS = (X0, Y0 - 300, X0 + 300, Y0)
TO_WGS = Transformer.from_crs(CRS, "EPSG:4326", always_xy=True)


def _osm(path, ways, extra_nodes=(), crs=CRS):
    """Write an OSM XML extract: ``ways`` = [(list of (x, y) in ``crs``, {tag: value})]."""
    to_wgs = TO_WGS if crs == CRS else Transformer.from_crs(crs, "EPSG:4326", always_xy=True)
    nodes, out, nid = [], [], 1
    for k, (pts, tags) in enumerate(ways):
        refs = []
        for x, y in pts:
            lon, lat = to_wgs.transform(x, y)
            nodes.append(f'<node id="{nid}" lat="{lat:.9f}" lon="{lon:.9f}"/>')
            refs.append(nid)
            nid += 1
        out.append(f'<way id="{100 + k}">' + "".join(f'<nd ref="{r}"/>' for r in refs)
                   + "".join(f'<tag k="{a}" v="{b}"/>' for a, b in tags.items()) + "</way>")
    path.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<osm version="0.6" generator="test">\n'
                    + "\n".join(nodes + list(extra_nodes) + out) + "\n</osm>\n")
    return str(path)


def _scene():
    """Grass with a paved road (west-east, row 100) and an earth track (north-south, col 200,
    from the road to the south edge)."""
    rs = np.random.default_rng(0)
    img = np.empty((300, 300, 3), np.float32)
    img[:] = (98, 118, 70)
    img += rs.normal(0, 6, img.shape)
    img[96:104, :] = (98, 98, 102)
    img[104:, 197:203] = (150, 118, 84)
    img[104:, 199:201] = (110, 120, 75)  # grass strip between the ruts
    img += rs.normal(0, 2, img.shape)
    return np.clip(img, 0, 255).astype(np.uint8)


def _main_road():
    return [(X0 - 50, Y0 - 100), (X0 + 120, Y0 - 100.5), (X0 + 350, Y0 - 100)]


def test_osm_extract_is_read_reprojected_clipped_with_width_and_surface(tmp_path):
    p = _osm(tmp_path / "roads.osm", [
        (_main_road(), {"highway": "secondary", "surface": "asphalt", "lanes": "2"}),
        ([(X0 + 10, Y0 - 10), (X0 + 60, Y0 - 20)], {"highway": "track", "tracktype": "grade2"}),
        ([(X0 + 20, Y0 - 200), (X0 + 80, Y0 - 250)], {"highway": "footway"}),  # not a road
        ([(X0 + 20, Y0 - 270), (X0 + 80, Y0 - 280)], {"highway": "track", "width": "3 m", "surface": "dirt"}),
    ])
    gdf, warns = V.read_road_vectors(p, crs=CRS, bounds=BOUNDS)
    assert warns == []
    assert gdf.crs.to_epsg() == 32614
    assert list(gdf.highway) == ["secondary", "track", "track"]
    assert list(gdf.surface) == ["paved", "gravel", "earth"]
    assert gdf.width_m.tolist() == pytest.approx([6.5, 3.5, 3.0])
    x0, y0, x1, y1 = gdf.total_bounds
    assert x0 >= BOUNDS[0] - 1e-6 and x1 <= BOUNDS[2] + 1e-6  # clipped to the tile
    assert abs(gdf.geometry.iloc[0].coords[0][1] - (Y0 - 100.147)) < 0.01  # reprojected back, clipped at X0


def test_geojson_in_another_crs_is_reprojected(tmp_path):
    tr = Transformer.from_crs(CRS, "EPSG:3857", always_xy=True)
    line = LineString([tr.transform(*p) for p in _main_road()])
    p = tmp_path / "roads.geojson"
    gpd.GeoDataFrame({"highway": ["primary"]}, geometry=[line], crs="EPSG:3857").to_file(p, driver="GeoJSON")
    gdf, _ = V.read_road_vectors(str(p), crs=CRS, bounds=BOUNDS)
    assert len(gdf) == 1 and gdf.width_m.iloc[0] == 9.0 and gdf.surface.iloc[0] is None
    assert abs(gdf.geometry.iloc[0].coords[0][1] - (Y0 - 100.147)) < 0.05


def test_file_without_crs_is_refused_unless_declared(tmp_path):
    p = tmp_path / "roads.parquet"
    gpd.GeoDataFrame({"width": [4.0]}, geometry=[LineString(_main_road())]).to_parquet(p)
    with pytest.raises(InputError, match="roads.parquet.*no CRS"):
        V.read_road_vectors(str(p), crs=CRS, bounds=BOUNDS)
    gdf, _ = V.read_road_vectors(str(p), crs=CRS, bounds=BOUNDS, declared_crs=CRS)
    assert len(gdf) == 1 and gdf.width_m.iloc[0] == 4.0


def test_broken_far_and_missing_geometries_warn_never_crash(tmp_path):
    import shapely

    bad = shapely.from_wkt("POLYGON ((0 0, 10 10, 10 0, 0 10, 0 0))")  # bow-tie: invalid
    bad = shapely.affinity.translate(bad, X0 + 100, Y0 - 150)
    far = LineString([(X0 + 1e5, Y0), (X0 + 1e5 + 50, Y0)])
    p = tmp_path / "mixed.gpkg"
    gpd.GeoDataFrame({"highway": [None, None, None]}, geometry=[bad, far, LineString(_main_road())],
                     crs=CRS).to_file(p, driver="GPKG")
    gdf, warns = V.read_road_vectors(str(p), crs=CRS, bounds=BOUNDS)
    assert any("repaired" in w for w in warns)
    assert any("dropped" in w for w in warns)  # the repaired bow-tie is an area, not a line
    assert list(gdf.vector_id) == [3]  # the far line is clipped away (GeoPackage FIDs count from 1)
    only_far = tmp_path / "far.geojson"
    gpd.GeoDataFrame(geometry=[far], crs=CRS).to_file(only_far, driver="GeoJSON")
    gdf2, warns2 = V.read_road_vectors(str(only_far), crs=CRS, bounds=BOUNDS)
    assert len(gdf2) == 0 and any("outside the tile" in w for w in warns2)
    # an empty vector table merges into nothing: detected roads only
    net = R.extract_road_network(TileContext(key="", transform=TF, pixel_size=1.0, crs=CRS, rgb=_scene()),
                                 np.ones((300, 300), bool), vector_roads=gdf2)
    assert (net.edges["source"] == "detected").all()
    with pytest.raises(InputError, match="does not exist"):
        V.read_road_vectors(str(tmp_path / "nope.osm"), crs=CRS)


def test_osm_extract_without_roads_warns(tmp_path):
    p = _osm(tmp_path / "buildings.osm", [([(X0 + 10, Y0 - 10), (X0 + 30, Y0 - 10), (X0 + 30, Y0 - 30)],
                                           {"building": "yes"})])
    gdf, warns = V.read_road_vectors(p, crs=CRS, bounds=BOUNDS)
    assert len(gdf) == 0 and any("no roads" in w for w in warns)


def test_vector_roads_are_trusted_and_detected_roads_fill_the_rest(tmp_path):
    """Synthetic farm: roads 1-2 as an OSM extract, 3-4 only in the image."""
    from farm_pipeline.synth.farm import CLASS_GRASS, CLASS_ROAD, generate_farm

    s = generate_farm(seed=0, size_m=512, pixel_size=1.0)
    given = s.roads[s.roads.road_id.isin([1, 2])]
    ways = [([tuple(c) for c in g.coords], {"highway": "secondary", "surface": "asphalt"}) for g in given.geometry]
    p = _osm(tmp_path / "farm.osm", ways, crs=s.crs)
    H, W = s.shape
    bounds = (s.transform.c, s.transform.f - H, s.transform.c + W, s.transform.f)
    vec, warns = V.read_road_vectors(str(p), crs=s.crs, bounds=bounds)
    assert warns == [] and len(vec) == 2
    bg = np.isin(s.class_map, [CLASS_GRASS, CLASS_ROAD])
    net = R.extract_road_network(TileContext(key="", transform=s.transform, pixel_size=s.pixel_size, crs=s.crs,
                                             rgb=s.rgb),
                                 bg, vector_roads=vec)
    e = net.edges
    v = e[e.source == "vector"]
    assert (v.surface == "paved").all() and (v.surface_source == "tag").all() and (v.width_m == 7.5).all()
    ref = given.geometry.unary_union
    # the vector geometry is kept (not straightened or moved)
    for g in v.geometry:
        assert max(ref.distance(shapely_point(c)) for c in g.coords) < 0.2
    # no detected duplicate along a vector road; the image-only roads are found
    d = e[e.source == "detected"]
    assert len(d)
    assert all(g.interpolate(0.5, normalized=True).distance(ref) > 3 for g in d.geometry)
    other = s.roads[s.roads.road_id.isin([3, 4])].geometry.unary_union
    assert sum(g.length for g in d.geometry if g.centroid.distance(other) < 3) > 150
    # the T junction of road 3 on the vector road 2 is kept
    jn = net.nodes[net.nodes["type"] == "Junction"]
    pj = [pt for kind, pt in zip(s.junctions.kind, s.junctions.geometry) if kind == "T"]
    assert any(min(g.distance(pt) for g in jn.geometry) < 10 for pt in pj)


def shapely_point(c):
    from shapely.geometry import Point

    return Point(c[0], c[1])


def test_vector_ways_sharing_nodes_give_a_junction_and_curves_are_kept():
    # a T of two vector ways sharing a node, and a bend of 40 degrees: Junction + Curvy
    a = LineString([(X0 + 20, Y0 - 150), (X0 + 150, Y0 - 150), (X0 + 280, Y0 - 150)])
    b = LineString([(X0 + 150, Y0 - 150), (X0 + 150, Y0 - 60), (X0 + 210, Y0 - 10)])
    vec = gpd.GeoDataFrame({"width_m": [6.0, 4.0], "surface": [None, None]}, geometry=[a, b], crs=CRS)
    img = np.full((300, 300, 3), (98, 118, 70), np.uint8)
    net = R.extract_road_network(TileContext(key="", transform=TF, pixel_size=1.0, crs=CRS, rgb=img),
                                 np.ones((300, 300), bool), vector_roads=vec)
    n = net.nodes
    j = n[n["type"] == "Junction"]
    assert len(j) == 1 and j.geometry.iloc[0].distance(shapely_point((X0 + 150, Y0 - 150))) < 1.0
    assert (n["type"] == "Curvy").sum() >= 1
    assert set(net.edges.source) == {"vector"} and set(net.edges.width_m) == {6.0, 4.0}


def test_surface_classes_from_the_image():
    lab = lambda c: cv2.cvtColor(np.full((40, 200, 3), c, np.uint8), cv2.COLOR_RGB2LAB)  # noqa: E731
    line = np.array([[5.0, 20.0], [195.0, 20.0]])
    assert R.classify_surface(R.surface_features(lab((98, 98, 102)), line, 6)) == "paved"
    assert R.classify_surface(R.surface_features(lab((172, 164, 150)), line, 6)) == "gravel"
    assert R.classify_surface(R.surface_features(lab((150, 118, 84)), line, 6)) == "earth"
    assert R.classify_surface(None) == "gravel"
    assert V.surface_class("asphalt") == "paved" and V.surface_class("compacted") == "gravel"
    assert V.surface_class("dirt") == "earth" and V.surface_class("weird") is None


def test_region_config_road_vectors_key(tmp_path):
    base = {"name": "r", "imagery": "x.tif"}
    c = region_from_dict({**base, "road_vectors": "roads.osm.pbf"}, base_dir=str(tmp_path))
    assert c.road_vectors.path == "roads.osm.pbf" and c.road_vectors_path == str(tmp_path / "roads.osm.pbf")
    c = region_from_dict({**base, "road_vectors": {"path": "r.parquet", "crs": "EPSG:32614"}})
    assert c.road_vectors.crs == "EPSG:32614"
    with pytest.raises(ConfigError, match="road_vectors.*colour"):
        region_from_dict({**base, "road_vectors": {"path": "r.osm", "colour": 1}}, source="reg.yaml")
    with pytest.raises(ConfigError, match="reg.yaml.*road_vectors.crs"):
        region_from_dict({**base, "road_vectors": {"path": "r.osm", "crs": "EPSG:nope"}}, source="reg.yaml")


def test_ribbon_colour_follows_surface():
    from farm_pipeline.core.geo import GeoRaster
    from farm_pipeline.scene.build import ROAD_SURFACE_COLOURS, _srgb8_to_linear8, road_ribbons
    from farm_pipeline.scene.terrain import terrain_mesh

    dem = GeoRaster(np.zeros((1, 64, 64), np.float32), Affine(1, 0, 0, 0, -1, 64), CRS, nodata=None)
    mesh = terrain_mesh(dem)
    edges = gpd.GeoDataFrame({"width_m": [4.0], "surface": ["earth"]},
                             geometry=[LineString([(5, 32), (60, 32)])], crs=CRS)
    rm = road_ribbons(edges, mesh)
    brown = _srgb8_to_linear8(ROAD_SURFACE_COLOURS["earth"])
    assert np.abs(rm.colors[:, :3].astype(int) - brown).max() <= 25
    assert rm.colors[:, 0].mean() > rm.colors[:, 2].mean() + 10  # brown, not grey


def test_hostile_vector_tables_never_crash_the_merge():
    """A caller's own table: another CRS, multi-lines, a closed loop (roundabout), a duplicated
    vertex, a line crossing another without a shared node, NaN widths, a point."""
    from shapely.geometry import MultiLineString, Point

    loop = LineString([(X0 + 100, Y0 - 100), (X0 + 120, Y0 - 100), (X0 + 120, Y0 - 120), (X0 + 100, Y0 - 100)])
    multi = MultiLineString([[(X0 + 10, Y0 - 200), (X0 + 90, Y0 - 200)], [(X0 + 150, Y0 - 10), (X0 + 150, Y0 - 290)]])
    dup = LineString([(X0 + 10, Y0 - 250), (X0 + 10, Y0 - 250), (X0 + 290, Y0 - 250)])
    vec = gpd.GeoDataFrame({"width_m": [5.0, np.nan, 4.0, 3.0], "surface": ["earth", None, "weird", None]},
                           geometry=[loop, multi, dup, Point(X0 + 5, Y0 - 5)], crs=CRS).to_crs("EPSG:4326")
    img = _scene()
    net = R.extract_road_network(TileContext(key="", transform=TF, pixel_size=1.0, crs=CRS, rgb=img),
                                 np.ones((300, 300), bool), vector_roads=vec)
    e = net.edges
    assert (e.source == "vector").sum() >= 4 and np.isfinite(e.width_m).all()
    assert set(e.surface) <= set(R.SURFACES)
    # the multi-line's vertical part crosses the duplicated-vertex line: a Junction there
    jn = net.nodes[net.nodes["type"] == "Junction"]
    assert any(g.distance(Point(X0 + 150, Y0 - 250)) < 1.0 for g in jn.geometry)
    assert R.to_networkx(net.nodes, e).number_of_edges() > 0

"""Building footprints given as vectors (issue 21 item 5): reprojected, repaired, clipped, refused."""

import geopandas as gpd
import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Polygon, box

from farm_pipeline.core.errors import InputError
from farm_pipeline.io.vectors import read_building_footprints
from farm_pipeline.segmentation.buildings import Buildings, with_footprints

CRS = "EPSG:32615"
X0, Y0 = 500000.0, 4600000.0


def _write(tmp_path, geoms, crs, name="b.geojson"):
    p = tmp_path / name
    gpd.GeoDataFrame({"name": [f"b{i}" for i in range(len(geoms))]}, geometry=geoms, crs=crs).to_file(p)
    return p


def test_footprints_in_another_crs_are_reprojected_and_clipped(tmp_path):
    a = box(X0 + 10, Y0 + 10, X0 + 30, Y0 + 20)
    far = box(X0 + 5000, Y0, X0 + 5010, Y0 + 10)
    wgs = gpd.GeoSeries([a, far], crs=CRS).to_crs("EPSG:4326")
    p = _write(tmp_path, list(wgs.values), "EPSG:4326")
    fp, warnings = read_building_footprints(p, crs=CRS, bounds=(X0, Y0, X0 + 100, Y0 + 100))
    assert len(fp) == 1 and fp.crs.to_epsg() == 32615 and not warnings
    assert fp.geometry.iloc[0].symmetric_difference(a).area < 0.05 * a.area


def test_broken_and_non_polygon_features_are_repaired_or_dropped(tmp_path):
    bowtie = Polygon([(X0, Y0), (X0 + 10, Y0 + 10), (X0 + 10, Y0), (X0, Y0 + 10)])  # self-intersecting
    line = LineString([(X0, Y0), (X0 + 50, Y0 + 50)])
    p = _write(tmp_path, [bowtie, line], CRS)
    fp, warnings = read_building_footprints(p, crs=CRS)
    assert len(fp) == 2 and all(g.is_valid and g.geom_type == "Polygon" for g in fp.geometry)
    assert any("repaired" in w for w in warnings) and any("not polygons" in w for w in warnings)


def test_no_crs_missing_file_and_no_polygons_are_clear_errors(tmp_path):
    nocrs = tmp_path / "nocrs.shp"  # a shapefile without .prj: no CRS
    gpd.GeoDataFrame(geometry=[box(X0, Y0, X0 + 10, Y0 + 10)]).to_file(nocrs)
    with pytest.raises(InputError, match="no CRS"):
        read_building_footprints(nocrs, crs=CRS)
    fp, _ = read_building_footprints(nocrs, crs=CRS, declared_crs=CRS)  # declared in the region config
    assert len(fp) == 1 and fp.geometry.iloc[0].equals(box(X0, Y0, X0 + 10, Y0 + 10))
    with pytest.raises(InputError, match="does not exist"):
        read_building_footprints(tmp_path / "missing.geojson", crs=CRS)
    lines = _write(tmp_path, [LineString([(X0, Y0), (X0 + 5, Y0 + 5)])], CRS, "lines.geojson")
    with pytest.raises(InputError, match="no polygon"):
        read_building_footprints(lines, crs=CRS)
    bad = tmp_path / "bad.geojson"
    bad.write_text("{not json")
    with pytest.raises(InputError, match="building footprints"):
        read_building_footprints(bad, crs=CRS)


def test_vector_footprints_replace_the_detected_buildings_they_touch():
    det = np.zeros((40, 40), np.int32)
    det[5:10, 5:10] = 1  # touched by the vector footprint: replaced
    det[30:35, 30:35] = 2  # not touched: kept
    built = det > 0
    b = Buildings(det, built, {1: "rect", 2: "rect"}, "ndvi")
    fp = np.zeros((40, 40), np.int32)
    fp[4:12, 4:14] = 1
    out = with_footprints(b, fp)
    assert out.method == "ndvi+vectors"
    assert (out.building_ids[4:12, 4:14] > 0).all() and (out.building_ids[30:35, 30:35] > 0).all()
    assert len(np.unique(out.building_ids)) == 3  # 0, the footprint, the kept detection
    assert sorted(out.shapes.values()) == ["rect", "vector"]
    assert (out.built >= (out.building_ids > 0)).all()
    with pytest.raises(InputError, match="building_vectors"):
        with_footprints(b, fp[:5])

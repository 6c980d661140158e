"""farm_pipeline.checks.check_strands_in_fields: share of dense-strand vertices inside their grown field."""

import geopandas as gpd
import pandas as pd
from shapely.geometry import LineString, box

from farm_pipeline.checks import check_strands_in_fields


def test_strands_in_fields_counts_vertices_per_field_with_tolerance():
    fields = gpd.GeoDataFrame({"field_id": [1, 2]}, geometry=[box(0, 0, 10, 10), box(20, 0, 30, 10)])
    strands = gpd.GeoDataFrame(
        {"field_id": [1, 1, 2, 2, 3]},
        geometry=[LineString([(1, 1), (9, 1)]),  # inside
                  LineString([(1, 5), (11, 5)]),  # last vertex 1 m outside: within the 1.5 m tolerance
                  LineString([(21, 2), (29, 2)]),
                  LineString([(21, 5), (35, 5)]),  # last vertex 5 m outside field 2
                  LineString([(0, 0), (100, 100)])])  # field 3 has no polygon: not counted
    passed, msg, stats = check_strands_in_fields(strands, fields)
    assert stats["vertices"] == 8 and stats["inside_share"] == round(7 / 8, 4)
    assert not passed and stats["worst_field"] == 2 and stats["worst_field_share"] == 0.5
    ok, _, st = check_strands_in_fields(strands.iloc[:3], fields)
    assert ok and st["inside_share"] == 1.0
    assert check_strands_in_fields(pd.DataFrame(), fields)[0]

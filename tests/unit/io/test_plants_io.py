"""The compact crop_instances format: small, lossless where it matters, byte-deterministic."""

import numpy as np
import pandas as pd
import pyarrow.parquet as pq

from farm_pipeline.fields.placement import PLANT_COLUMNS, plants_to_geodataframe
from farm_pipeline.io.plants import PlantInstances, is_plants_file, read_crop_instances, write_crop_instances
from farm_pipeline.io.raster import read_geoparquet, write_geoparquet

X0, Y0 = 500000.0, 4599488.0


def _plants(n=200_000, seed=0):
    rs = np.random.default_rng(seed)
    rows = np.repeat(np.arange(n // 1000), 1000)
    along = np.tile(np.arange(1000) * 0.2, n // 1000)
    df = pd.DataFrame({
        "field_id": rows % 7 + 1, "crop": np.where(rows % 2, "corn", "wheat"),
        "model": np.where(rows % 2, "corn_v1", "wheat_v2"), "stage": (rows % 4).astype(np.int16),
        "vitality": rs.random(n), "yaw": rs.random(n) * 2 * np.pi, "scale": 0.8 + 0.4 * rs.random(n),
        "height_m": 0.5 + rs.random(n), "x": X0 + 3.0 + along, "y": Y0 + 0.76 * rows + 0.3, "z": 210 + rs.random(n)})
    gdf = plants_to_geodataframe(df[PLANT_COLUMNS], "EPSG:32615")
    gdf["tile"] = "t__c000_r000"
    return gdf


def test_roundtrip_small_and_deterministic(tmp_path):
    gdf = _plants()
    p = write_crop_instances(PlantInstances(gdf, "EPSG:32615", (X0, Y0)), tmp_path / "a.parquet")
    write_crop_instances(PlantInstances(gdf, "EPSG:32615", (X0, Y0)), tmp_path / "b.parquet")
    assert p.read_bytes() == (tmp_path / "b.parquet").read_bytes()
    wide = write_geoparquet(gdf, tmp_path / "wide.parquet")
    assert p.stat().st_size * 4 < wide.stat().st_size  # far smaller than one GeoParquet row per plant
    assert p.stat().st_size / len(gdf) < 9.0  # bytes per plant (random yaw/scale/vitality dominate)
    assert is_plants_file(p) and not is_plants_file(wide)
    assert "geometry" not in pq.read_schema(p).names  # no point column beside x / y

    back = read_crop_instances(p)
    assert back.crs.to_epsg() == 32615 and len(back) == len(gdf)
    assert list(back.columns) == PLANT_COLUMNS + ["tile", "geometry"]
    assert (back["crop"] == gdf["crop"]).all() and (back["model"] == gdf["model"]).all()
    assert (back["tile"] == "t__c000_r000").all() and (back["field_id"] == gdf["field_id"]).all()
    assert (back["stage"] == gdf["stage"]).all()
    for c, tol in (("x", 1e-3), ("y", 1e-3), ("z", 1e-3), ("yaw", 4e-3), ("scale", 1e-3), ("vitality", 5e-4),
                   ("height_m", 1e-3)):
        assert np.abs(back[c].to_numpy() - gdf[c].to_numpy()).max() <= tol, c
    assert (back["x"] <= gdf["x"] + 1e-9).all()  # floored: a plant in [minx, maxx) stays in the core
    assert np.allclose(back.geometry.x, back["x"]) and np.allclose(back.geometry.y, back["y"])
    # the IO manager's generic reader gives the same frame; columns can be chosen
    assert read_geoparquet(p).equals(back)
    sub = read_crop_instances(p, columns=["crop", "yaw"], geometry=False)
    assert list(sub.columns) == ["crop", "yaw"] and len(sub) == len(gdf)


def test_empty_and_legacy(tmp_path):
    empty = plants_to_geodataframe(pd.DataFrame(), "EPSG:32615")
    p = write_crop_instances(PlantInstances(empty, "EPSG:32615", (X0, Y0)), tmp_path / "e.parquet")
    back = read_crop_instances(p)
    assert len(back) == 0 and "geometry" in back.columns
    legacy = write_geoparquet(_plants(2000), tmp_path / "old.parquet")  # the GeoParquet of before still reads
    assert len(read_crop_instances(legacy)) == 2000


def test_io_manager_partial_reads_of_compact_plants(tmp_path):
    """tile_scene's points_xy input and the density check's read_columns get metres, not stored mm."""
    from resources.io import _read_local

    gdf = _plants(5000)
    p = write_crop_instances(PlantInstances(gdf, "EPSG:32615", (X0, Y0)), tmp_path / "t.parquet")
    xy = _read_local(p, "parquet", points_xy=True)
    assert "geometry" not in xy.columns and np.abs(xy["x"].to_numpy() - gdf["x"].to_numpy()).max() <= 1e-3
    cols = _read_local(p, "parquet", columns=["crop", "y"])
    assert list(cols.columns) == ["crop", "y"] and np.abs(cols["y"].to_numpy() - gdf["y"].to_numpy()).max() <= 1e-3

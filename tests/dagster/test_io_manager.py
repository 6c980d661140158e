"""The artifact IO manager: format by type, CRS kept, atomic writes, local and fsspec roots."""

import geopandas as gpd
import numpy as np
import pandas as pd
import pytest
from affine import Affine
from dagster import AssetIn, StaticPartitionsDefinition, asset, materialize
from rasterio.crs import CRS
from shapely.geometry import Point

from farm_pipeline.core.geo import GeoRaster
from resources.io import FarmArtifactIOManager

parts = StaticPartitionsDefinition(["reg__c000_r000", "reg__c001_r000"])


@asset(partitions_def=parts)
def raster_a(context):
    v = np.zeros((40, 50), bool)
    v[5:, :] = True
    return GeoRaster(np.full((2, 40, 50), int(context.partition_key[-6]), np.uint8),
                     Affine(0.5, 0, 1000, 0, -0.5, 2000), CRS.from_epsg(32615),
                     band_names=("a", "b"), valid=v)


@asset(partitions_def=parts)
def points_b(context, raster_a):
    assert isinstance(raster_a, GeoRaster) and raster_a.crs.to_epsg() == 32615
    assert raster_a.band_names == ("a", "b") and raster_a.valid[:5].sum() == 0 and raster_a.valid[5:].all()
    return gpd.GeoDataFrame({"v": [int(raster_a.data[0, 0, 0])]}, geometry=[Point(1, 2)], crs=raster_a.crs)


@asset(partitions_def=parts, metadata={"format": "glb"})
def blob_c(points_b):
    assert points_b.crs.to_epsg() == 32615
    return b"glTF" + bytes([int(points_b.v.iloc[0])])


@asset(partitions_def=parts)
def table_d(points_b):
    return pd.DataFrame({"x": [1.5]})


@asset
def summary(context):
    return {"b": [1, 2], "a": np.float32(0.5)}


@pytest.mark.parametrize("scheme", ["local", "memory"])
def test_round_trip_all_types(tmp_path, scheme):
    root = str(tmp_path / "art") if scheme == "local" else f"memory://farm-test-{tmp_path.name}"
    io = FarmArtifactIOManager(root=root)
    for key in parts.get_partition_keys():
        res = materialize([raster_a, points_b, blob_c, table_d], partition_key=key, resources={"io_manager": io})
        assert res.success
    assert materialize([summary], resources={"io_manager": io}).success
    from upath import UPath

    r = UPath(root)
    names = sorted(p.name for p in (r / "raster_a").iterdir())
    assert names == ["reg__c000_r000.tif", "reg__c001_r000.tif"]
    assert (r / "blob_c" / "reg__c001_r000.glb").read_bytes() == b"glTF\x01"
    assert (r / "points_b" / "reg__c000_r000.parquet").exists()
    assert (r / "summary" / "summary.json").read_text().index('"a"') < (r / "summary" / "summary.json").read_text().index('"b"')
    # no temp files left behind
    assert not [p for p in (r / "raster_a").iterdir() if p.name.startswith(".")]


def test_unsafe_partition_key_rejected(tmp_path):
    bad = StaticPartitionsDefinition(["..", "ok"])

    @asset(partitions_def=bad)
    def thing():
        return {"x": 1}

    root = tmp_path / "a" / "root"
    res = materialize([thing], partition_key="..", resources={"io_manager": FarmArtifactIOManager(root=str(root))},
                      raise_on_error=False)
    assert not res.success
    msgs = " ".join(str(e.event_specific_data) for e in res.all_events if e.is_failure)
    assert "unsafe partition key" in msgs
    assert [p for p in tmp_path.rglob("*") if p.is_file()] == []


def test_failed_write_leaves_no_artifact(tmp_path, monkeypatch):
    import farm_pipeline.io.raster as rio

    def boom(*a, **k):
        raise OSError("disk full")

    monkeypatch.setattr(rio.rasterio, "open", boom)
    res = materialize([raster_a], partition_key="reg__c000_r000",
                      resources={"io_manager": FarmArtifactIOManager(root=str(tmp_path))}, raise_on_error=False)
    assert not res.success
    assert list((tmp_path / "raster_a").iterdir()) == []


@asset(partitions_def=parts)
def plants_p(context):
    x = np.array([1000.5, 1001.25, 1002.0])
    return gpd.GeoDataFrame({"crop": ["corn", "corn", "wheat"], "x": x, "y": x + 1.0},
                            geometry=gpd.points_from_xy(x, x + 1.0), crs="EPSG:32615")


@asset(partitions_def=parts, ins={"plants_p": AssetIn("plants_p", metadata={"points_xy": True})})
def uses_xy(plants_p):
    assert type(plants_p) is pd.DataFrame and "geometry" not in plants_p.columns  # no points built
    return {"x": plants_p["x"].tolist(), "crop": plants_p["crop"].tolist()}


@asset(partitions_def=parts, ins={"plants_p": AssetIn("plants_p", metadata={"columns": ["crop"]})})
def uses_crop(plants_p):
    assert list(plants_p.columns) == ["crop"]
    return {"n": int(len(plants_p))}


@asset(partitions_def=parts)
def uses_all(plants_p):
    assert isinstance(plants_p, gpd.GeoDataFrame) and plants_p.crs.to_epsg() == 32615
    assert plants_p.geometry.x.tolist() == plants_p["x"].tolist()
    return {"n": int(len(plants_p))}


def test_inputs_can_read_part_of_a_point_layer(tmp_path):
    """Point layers are stored as GeoArrow points; an input may skip the geometry (points_xy) or
    read a few columns; read_columns reads columns of an artifact directly (asset checks)."""
    import json

    import pyarrow.parquet as pq

    io = FarmArtifactIOManager(root=str(tmp_path))
    res = materialize([plants_p, uses_xy, uses_crop, uses_all], partition_key="reg__c000_r000",
                      resources={"io_manager": io})
    assert res.success
    p = tmp_path / "plants_p" / "reg__c000_r000.parquet"
    geo = json.loads(pq.read_schema(p).metadata[b"geo"])
    assert geo["columns"]["geometry"]["encoding"] == "point"
    assert json.loads((tmp_path / "uses_xy" / "reg__c000_r000.json").read_text())["x"] == [1000.5, 1001.25, 1002.0]
    assert json.loads((tmp_path / "uses_crop" / "reg__c000_r000.json").read_text()) == {"n": 3}
    got = io.read_columns("plants_p", "reg__c000_r000", ["crop"])
    assert got["crop"].tolist() == ["corn", "corn", "wheat"]
    with pytest.raises(Exception, match="not found"):
        io.read_columns("plants_p", "reg__c001_r000", ["crop"])


@asset(partitions_def=parts, metadata={"storage": "cog"})
def cog_raster(context):
    rs = np.random.default_rng(int(context.partition_key[-6]))
    v = np.ones((600, 700), bool)
    v[:50] = False
    return GeoRaster(rs.random((1, 600, 700)).astype(np.float32), Affine(0.5, 0, 1000, 0, -0.5, 2000),
                     CRS.from_epsg(32615), band_names=("vitality",), valid=v, nodata=None)


@asset(partitions_def=parts)
def reads_cog(cog_raster):
    assert cog_raster.band_names == ("vitality",) and cog_raster.valid[:50].sum() == 0 and cog_raster.valid[50:].all()
    return {"mean": float(cog_raster.data.mean())}


def test_cog_storage_is_a_cloud_optimized_geotiff_and_reads_back(tmp_path):
    import rasterio

    from resources.io import FarmArtifactIOManager as IOM

    key = "reg__c001_r000"
    res = materialize([cog_raster, reads_cog], partition_key=key, resources={"io_manager": IOM(root=str(tmp_path))})
    assert res.success
    p = tmp_path / "cog_raster" / f"{key}.tif"
    first = p.read_bytes()
    with rasterio.open(p) as src:
        assert src.tags(ns="IMAGE_STRUCTURE").get("LAYOUT") == "COG"
        assert src.compression.name == "zstd" and src.block_shapes[0] == (512, 512)
        assert src.crs.to_epsg() == 32615 and src.descriptions == ("vitality",)
    assert materialize([cog_raster], partition_key=key, resources={"io_manager": IOM(root=str(tmp_path))}).success
    assert p.read_bytes() == first  # byte-deterministic

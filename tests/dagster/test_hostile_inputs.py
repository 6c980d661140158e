"""Hostile and broken input: property-based configs and edits, damaged rasters, odd rasters,
path traversal.  Every case ends in a clear FarmSceneError naming the input (or a valid
result), never another exception, and nothing is written outside the artifact root."""

import numpy as np
import pytest
import yaml
from affine import Affine
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image

from farm_pipeline.core.config import region_from_dict
from farm_pipeline.editing import load_edits
from farm_pipeline.core.errors import ConfigError, FarmSceneError, InputError
from farm_pipeline.io.raster import open_imagery, read_tile_elevation, read_tile_imagery, region_grid
from farm_pipeline.core.config import load_region
from farm_pipeline.core.tiles import parse_tile_key

from tests.conftest import random_rgb, write_region, write_tif

scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), st.floats(allow_nan=True),
                    st.text(max_size=30), st.lists(st.integers(-5, 5), max_size=3))
keys = st.sampled_from(["name", "imagery", "pixel_size", "origin", "crs", "elevation", "tile_size_m", "halo_m",
                        "seed", "edits", "templates", "bogus", "../x", "params", "crops"])


@settings(max_examples=200, deadline=None)
@given(st.dictionaries(keys, scalars, max_size=8))
def test_region_config_property(d):
    try:
        cfg = region_from_dict(d, "fuzz.yaml")
    except ConfigError as exc:
        assert "fuzz.yaml" in str(exc)
        return
    assert cfg.tile_size_m > 0 and 0 <= cfg.halo_m < cfg.tile_size_m
    assert "/" not in cfg.name and ".." not in cfg.name and "__" not in cfg.name


edit_field = st.fixed_dictionaries({}, optional={
    "tile": st.one_of(st.text(max_size=20), st.just("r__c000_r000"), st.just("../../etc/passwd")),
    "field_id": st.one_of(st.integers(-3, 10), st.text(max_size=3)),
    "at": st.one_of(st.lists(st.floats(allow_nan=True), max_size=3), st.text(max_size=4)),
    "crop": st.one_of(st.text(max_size=10), st.just("corn"), st.just("../corn")),
    "row_spacing_m": st.one_of(st.floats(allow_nan=True), st.text(max_size=3)),
    "growth_stage": st.integers(-2, 12),
    "vitality_offset": st.floats(-3, 3),
})


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.fixed_dictionaries({}, optional={
    "version": st.integers(0, 3), "fields": st.lists(edit_field, max_size=3),
    "region": st.dictionaries(st.sampled_from(["tree_count", "cluster_weights", "tree_spacing_m",
                                               "grass_projection", "bogus"]), scalars, max_size=3),
    "roads": st.lists(st.dictionaries(st.sampled_from(["points", "width_m"]), scalars), max_size=2)}))
def test_edits_property(tmp_path, doc):
    p = tmp_path / "edits.yaml"
    p.write_text(yaml.safe_dump(doc))
    try:
        e = load_edits(p)
    except ConfigError as exc:
        assert "edits.yaml" in str(exc)
        return
    for f in e.fields:
        assert (f.tile is None) != (f.at is None)
        if f.tile:
            parse_tile_key(f.tile)  # only well-formed keys survive validation


def _damaged(tmp_path, kind, how, seed):
    rs = np.random.default_rng(seed)
    arr = np.moveaxis(random_rgb(64, 64, seed=seed), 0, -1)
    p = tmp_path / f"image.{kind}"
    if kind == "tif":
        write_tif(p, np.moveaxis(arr, -1, 0))
    else:
        Image.fromarray(arr).save(p, quality=90) if kind == "jpg" else Image.fromarray(arr).save(p)
    b = bytearray(p.read_bytes())
    if how == "truncate":
        b = b[: int(len(b) * rs.uniform(0.05, 0.9))]
    else:
        for i in rs.integers(0, len(b), size=8):
            b[i] ^= 1 << int(rs.integers(0, 8))
    p.write_bytes(bytes(b))
    return p


@pytest.mark.parametrize("kind", ["tif", "png", "jpg"])
@pytest.mark.parametrize("how", ["truncate", "bitflip"])
@pytest.mark.parametrize("seed", range(4))
def test_damaged_files_give_named_errors_or_valid_tiles(tmp_path, kind, how, seed):
    p = _damaged(tmp_path, kind, how, seed)
    extra = {} if kind == "tif" else {"pixel_size": 1.0}
    cfg = load_region(write_region(tmp_path, imagery=p.name, tile_size_m=32, halo_m=4, **extra))
    try:
        _, g = region_grid(cfg)
        for t in g.tiles():
            r = read_tile_imagery(cfg, t)
            assert r.data.dtype == np.uint8 and r.data.shape[0] >= 3
    except InputError as exc:
        assert p.name in str(exc)


def test_odd_rasters(tmp_path):
    cases = {
        "tiny.tif": (random_rgb(1, 1), {}),
        "rotated.tif": (random_rgb(32, 32), {"transform": Affine(0.9, 0.3, 0, 0.3, -0.9, 0)}),
        "float.tif": (np.random.default_rng(0).random((3, 40, 40)).astype(np.float32) * 1000, {}),
        "u16.tif": ((random_rgb(40, 40).astype(np.uint16) * 250), {}),
    }
    for name, (data, kw) in cases.items():
        write_tif(tmp_path / name, data, **kw)
        cfg = load_region(write_region(tmp_path, name=name.split(".")[0], imagery=name, tile_size_m=20, halo_m=2))
        if name in ("tiny.tif", "rotated.tif"):
            with pytest.raises(InputError, match=name):
                open_imagery(cfg)
            continue
        _, g = region_grid(cfg)
        r = read_tile_imagery(cfg, g.tile(0, 0))
        assert r.data.dtype == np.uint8 and 0 < r.data.mean() < 255
    # a float raster with NaN holes: holes are invalid, not garbage
    d = np.random.default_rng(1).random((3, 40, 40)).astype(np.float32)
    d[:, :10] = np.nan
    write_tif(tmp_path / "nan.tif", d)
    cfg = load_region(write_region(tmp_path, name="nan", imagery="nan.tif", tile_size_m=20, halo_m=2))
    r = read_tile_imagery(cfg, region_grid(cfg)[1].tile(0, 0))
    assert not r.valid[:10].any() and r.valid[12:].all()


def test_dem_with_nans_wrong_crs_and_garbage(tmp_path):
    write_tif(tmp_path / "image.tif", random_rgb(64, 64))
    z = np.full((64, 64), 200.0, np.float32)
    z[10:30, 10:30] = np.nan
    write_tif(tmp_path / "dem_nan.tif", z)
    cfg = load_region(write_region(tmp_path, name="a", elevation="dem_nan.tif", tile_size_m=32, halo_m=4))
    e = read_tile_elevation(cfg, region_grid(cfg)[1].tile(0, 0), open_imagery(cfg).crs)
    assert np.isfinite(e.data).all() and np.allclose(e.data, 200.0)
    # a DEM in a CRS far away from the imagery (overlapping no tile): an error naming the DEM, not flat terrain
    write_tif(tmp_path / "dem_far.tif", z, crs="EPSG:32633")
    cfg = load_region(write_region(tmp_path, name="b", elevation="dem_far.tif", tile_size_m=32, halo_m=4))
    with pytest.raises(InputError, match=r"dem_far\.tif: the DEM overlaps no tile of region 'b'"):
        region_grid(cfg)
    (tmp_path / "dem_bad.tif").write_bytes(b"II*\x00garbage" * 10)
    cfg = load_region(write_region(tmp_path, name="c", elevation="dem_bad.tif", tile_size_m=32, halo_m=4))
    with pytest.raises(InputError, match="dem_bad.tif"):
        read_tile_elevation(cfg, region_grid(cfg)[1].tile(0, 0), open_imagery(cfg).crs)


@pytest.mark.parametrize("key", ["../../etc__c000_r000", "/etc/passwd", "file:///etc/passwd", "a__c000_r000/../../x",
                                 "a__c000_r000\x00", "s3://bucket/a__c000_r000"])
def test_traversal_keys_rejected(tmp_path, key):
    from dagster import DagsterInstance, materialize

    from assets.ingest import imagery_tile
    from resources import FarmArtifactIOManager, RegionCatalog

    write_tif(tmp_path / "image.tif", random_rgb(64, 64))
    cat = RegionCatalog(region_configs=[str(write_region(tmp_path, name="a", tile_size_m=32, halo_m=4))])
    inst = DagsterInstance.ephemeral()
    try:
        inst.add_dynamic_partitions("tiles", [key])
    except Exception:
        return  # Dagster itself refuses the key
    root = tmp_path / "root"
    res = materialize([imagery_tile], partition_key=key, instance=inst, raise_on_error=False,
                      resources={"regions": cat, "io_manager": FarmArtifactIOManager(root=str(root))})
    assert not res.success
    msgs = " ".join(str(e.event_specific_data) for e in res.all_events if e.is_failure)
    assert "not a tile key" in msgs
    written = [p for p in tmp_path.rglob("*") if p.is_file() and p.suffix == ".tif" and p.name != "image.tif"]
    assert written == []

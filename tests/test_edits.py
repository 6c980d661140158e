"""Edits: schema validation, which tiles an edit touches, and Dagster staleness per tile."""

import numpy as np
import pytest
import yaml
from dagster import AssetKey, DagsterInstance, asset, materialize
from dagster._core.definitions.data_version import StaleStatus
from dagster._core.definitions.observe import observe
from dagster._utils.test.data_versions import get_stale_status_resolver

from assets.edits import EDIT_SOURCES, field_crop_edits, field_layout_edits, tile_edits
from assets.ingest import imagery_tile
from assets.partitions import TILES, tiles_partitions
from farm_pipeline.config import load_region
from farm_pipeline.edits import load_edits, tile_edits_version
from farm_pipeline.errors import ConfigError
from farm_pipeline.raster_io import region_grid
from resources import FarmArtifactIOManager, RegionCatalog

from .conftest import write_region, write_tif


@pytest.fixture
def region(tmp_path):
    # 100 x 100 px at 1 m, origin (500000, 4600000): 2 x 2 tiles of 50 m, halo 5 m
    write_tif(tmp_path / "image.tif", np.full((3, 100, 100), 90, np.uint8))
    (tmp_path / "edits.yaml").write_text("version: 1\n")
    return write_region(tmp_path, name="alpha", tile_size_m=50, halo_m=5, edits="edits.yaml")


@pytest.mark.parametrize("doc, msg", [
    ({"fields": [{"tile": "alpha__c000_r000", "field_id": 2, "crop": "corn", "colour": 1}]}, "colour: unknown key"),
    ({"fields": [{"tile": "alpha__c000_r000", "field_id": 2}]}, "must change something"),
    ({"fields": [{"tile": "alpha__c000_r000", "field_id": 2, "at": [1, 2], "crop": "corn"}]}, "either"),
    ({"fields": [{"tile": "../../etc", "field_id": 2, "crop": "corn"}]}, "tile key"),
    ({"fields": [{"at": [1, 2], "row_spacing_m": -1}]}, "row_spacing_m"),
    ({"region": {"grass_projection": 1.5}}, "grass_projection"),
    ({"region": {"cluster_weights": [0, 0]}}, "cluster_weights"),
    ({"roads": [{"points": [[0, 0]]}]}, "points"),
    ({"version": 7}, "version"),
    (["not", "a", "mapping"], "mapping"),
])
def test_invalid_edits_named(tmp_path, doc, msg):
    p = tmp_path / "edits.yaml"
    p.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError) as ei:
        load_edits(p)
    assert "edits.yaml" in str(ei.value) and msg in str(ei.value)


def test_which_tiles_an_edit_touches(region, tmp_path):
    cfg = load_region(region)
    _, grid = region_grid(cfg)
    base = {t.key: tile_edits_version(load_edits(cfg.edits_path), t) for t in grid.tiles()}

    def touched(doc):
        (tmp_path / "edits.yaml").write_text(yaml.safe_dump(doc))
        e = load_edits(cfg.edits_path)
        return sorted(k for k in base if tile_edits_version(e, grid.tile_for_key(k)) != base[k])

    assert touched({"fields": [{"tile": "alpha__c001_r000", "field_id": 4, "crop": "wheat"}]}) == ["alpha__c001_r000"]
    # a point 2 m west of the vertical seam lies in tile (0,1)'s core and tile (1,1)'s halo
    assert touched({"fields": [{"at": [500048.0, 4599920.0], "growth_stage": 2}]}) == ["alpha__c000_r001",
                                                                                        "alpha__c001_r001"]
    assert touched({"fields": [{"at": [500020.0, 4599980.0], "growth_stage": 2}]}) == ["alpha__c000_r000"]
    assert len(touched({"region": {"tree_spacing_m": 9}})) == 4
    assert touched({"roads": [{"points": [[500010, 4599990], [500040, 4599960]]}]}) == ["alpha__c000_r000"]


def test_edit_parts_version_independently(region, tmp_path):
    """A row-spacing edit changes only the layout part's version, a crop edit only the crop part's."""
    from farm_pipeline.edits import EDIT_PARTS, edits_for_tile

    cfg = load_region(region)
    _, grid = region_grid(cfg)
    t = grid.tile_for_key("alpha__c001_r000")
    none = load_edits(None)

    def changed(doc):
        (tmp_path / "edits.yaml").write_text(yaml.safe_dump(doc))
        e = load_edits(cfg.edits_path)
        return [p for p in EDIT_PARTS if tile_edits_version(e, t, (p,)) != tile_edits_version(none, t, (p,))]

    f = {"tile": "alpha__c001_r000", "field_id": 4}
    assert changed({"fields": [{**f, "row_spacing_m": 0.9}]}) == ["layout"]
    assert changed({"fields": [{**f, "crop": "corn"}]}) == ["crop"]
    assert changed({"fields": [{**f, "crop": "corn", "growth_stage": 2}]}) == ["crop", "layout"]
    assert changed({"region": {"tree_spacing_m": 9}}) == ["region"]
    changed({"fields": [{**f, "crop": "corn", "growth_stage": 2}]})
    e = load_edits(cfg.edits_path)
    assert edits_for_tile(e, t, ("crop",)) == {"crop": [{"field_id": 4, "crop": "corn"}]}
    with pytest.raises(ConfigError, match="unknown edit parts"):
        edits_for_tile(e, t, ("colour",))


def test_edit_one_field_marks_only_that_tile_stale(region, tmp_path):
    """After an edit of one field and an observation, only that tile's downstream is stale;
    re-materialising the stale set rebuilds nothing else."""
    calls = []

    @asset(partitions_def=tiles_partitions, deps=[field_crop_edits])
    def uses_edits(context, imagery_tile):
        calls.append(context.partition_key)
        return {"n": 1}

    @asset(partitions_def=tiles_partitions, deps=[tile_edits, field_layout_edits])
    def uses_other_parts(context, imagery_tile):
        return {"n": 2}

    cat = RegionCatalog(region_configs=[str(region)])
    keys = cat.tile_keys()
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions(TILES, keys)
    res = {"regions": cat, "io_manager": FarmArtifactIOManager(root=str(tmp_path / "art"))}
    all_assets = [*EDIT_SOURCES, imagery_tile, uses_edits, uses_other_parts]
    observe(EDIT_SOURCES, instance=inst, resources=res)
    for k in keys:
        assert materialize(all_assets, selection=[imagery_tile, uses_edits, uses_other_parts], partition_key=k,
                           instance=inst, resources=res).success

    def status(name="uses_edits"):
        r = get_stale_status_resolver(inst, all_assets)
        return {k: r.get_status(AssetKey(name), k) for k in keys}

    assert set(status().values()) == {StaleStatus.FRESH}
    (tmp_path / "edits.yaml").write_text(yaml.safe_dump(
        {"fields": [{"tile": "alpha__c001_r000", "field_id": 3, "crop": "corn"}]}))
    observe(EDIT_SOURCES, instance=inst, resources=res)
    st = status()
    assert st.pop("alpha__c001_r000") == StaleStatus.STALE
    assert set(st.values()) == {StaleStatus.FRESH}
    # a crop edit does not touch what reads only the layout, region and road parts
    assert set(status("uses_other_parts").values()) == {StaleStatus.FRESH}
    # re-materialise the stale set: exactly one tile is recomputed, and everything is fresh again
    calls.clear()
    stale = [k for k, s in status().items() if s == StaleStatus.STALE]
    for k in stale:
        materialize(all_assets, selection=[uses_edits], partition_key=k, instance=inst, resources=res)
    assert calls == ["alpha__c001_r000"]
    assert set(status().values()) == {StaleStatus.FRESH}


def test_edit_cli_writes_file_and_reports_touched_tiles(region, tmp_path, capsys):
    from assets.edit_cli import main

    rc = main([str(region), "--no-rebuild", "field", "--tile", "alpha__c000_r001", "--field-id", "2",
               "--crop", "soybean", "--row-spacing", "0.5"])
    assert rc == 0
    assert "touches 1 tile" in capsys.readouterr().out
    e = load_edits(tmp_path / "edits.yaml")
    assert e.fields[0].crop == "soybean" and e.fields[0].row_spacing_m == 0.5
    # a second edit of the same field merges into its entry
    assert main([str(region), "--no-rebuild", "field", "--tile", "alpha__c000_r001", "--field-id", "2",
                 "--growth-stage", "2"]) == 0
    e = load_edits(tmp_path / "edits.yaml")
    assert len(e.fields) == 1 and e.fields[0].growth_stage == 2 and e.fields[0].crop == "soybean"
    assert main([str(region), "--no-rebuild", "field", "--tile", "alpha__c000_r001", "--field-id", "2"]) == 2
    assert "must change something" in capsys.readouterr().err

"""Edits: schema validation, which tiles an edit touches, and Dagster staleness per tile."""

from pathlib import Path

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
from farm_pipeline.core.config import load_region
from farm_pipeline.editing import load_edits, tile_edits_version
from farm_pipeline.core.errors import ConfigError
from farm_pipeline.io.raster import region_grid
from farm_pipeline.io.plants import read_crop_instances
from resources import FarmArtifactIOManager, RegionCatalog

from tests.conftest import tiny_edit_region, write_region, write_tif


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
    from farm_pipeline.editing import EDIT_PARTS, edits_for_tile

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


def _field_polygons(tmp_path, key, ids, monkeypatch):
    """A tile's field_polygons artifact (what the edit CLI checks field ids against)."""
    import geopandas as gpd
    from shapely.geometry import box

    monkeypatch.setenv("FARM_ARTIFACT_ROOT", str(tmp_path / "art"))
    (tmp_path / "art" / "field_polygons").mkdir(parents=True, exist_ok=True)
    gpd.GeoDataFrame({"field_id": list(ids), "area_m2": [1.0] * len(ids)}, geometry=[box(0, 0, 1, 1)] * len(ids),
                     crs="EPSG:32615").to_parquet(tmp_path / "art" / "field_polygons" / f"{key}.parquet")


def test_edit_cli_writes_file_and_reports_touched_tiles(region, tmp_path, capsys, monkeypatch):
    from assets.edit_cli import main

    _field_polygons(tmp_path, "alpha__c000_r001", [1, 2], monkeypatch)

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


# ---------------------------------------------------------------- issue 13: the edit flow's defects

def _other_region(tmp_path):
    """A second region (not served by the catalog under test) whose tiles the instance holds."""
    d = tmp_path / "other"
    d.mkdir()
    write_tif(d / "image.tif", np.full((3, 60, 60), 120, np.uint8))
    return write_region(d, name="other", tile_size_m=30, halo_m=2)


def test_observation_skips_partitions_of_regions_not_served(region, tmp_path):
    """An instance that also holds another region's tiles (as after run_sample.sh registers both
    samples) and a stale key outside the grid: observing the edit sources of one region must
    not fail on them, and versions only that region's tiles."""
    cat = RegionCatalog(region_configs=[str(region)])
    keys = cat.tile_keys()
    other = RegionCatalog(region_configs=[str(_other_region(tmp_path))]).tile_keys()
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions(TILES, [*keys, *other, "alpha__c009_r009"])
    (tmp_path / "edits.yaml").write_text(yaml.safe_dump(
        {"fields": [{"tile": "alpha__c001_r000", "field_id": 3, "row_spacing_m": 0.9}]}))
    res = observe(EDIT_SOURCES, instance=inst, resources={"regions": cat})
    assert res.success
    seen = {e.partition for e in inst.fetch_observations(AssetKey("field_layout_edits"), limit=100).records
            for e in [e.asset_observation]}
    assert seen == set(keys)


def _edits_bytes(tmp_path):
    return (tmp_path / "edits.yaml").read_bytes()


@pytest.mark.parametrize("argv, key, msg", [
    (["--tile", "alpha__c000_r001", "--field-id", "2", "--crop", "pineapple"], "fields.0.crop",
     "unknown crop 'pineapple'; known crops"),
    (["--at", "500020", "4599980", "--crop", "cron"], "fields.0.crop", "unknown crop 'cron'"),
    (["--tile", "alpha__c009_r009", "--field-id", "1", "--crop", "corn"], "fields.0.tile",
     "outside the region grid (2 x 2 tiles"),
    (["--tile", "other__c000_r000", "--field-id", "1", "--crop", "corn"], "fields.0.tile",
     "tile of region 'other', not of 'alpha'"),
    (["--at", "0", "0", "--vitality-offset", "-0.2"], "fields.0.at", "outside the region's extent"),
    (["--at", "nan", "4599980", "--vitality-offset", "-0.2"], "fields.0.at.0", "finite number"),
    (["--tile", "alpha__c000_r001", "--field-id", "2", "--row-spacing", "inf"], "fields.0.row_spacing_m",
     "finite number"),
    (["--tile", "alpha__c000_r001", "--field-id", "2", "--row-spacing", "-0.5"], "fields.0.row_spacing_m",
     "greater than 0"),
])
def test_edit_cli_refuses_bad_edits_before_writing(region, tmp_path, capsys, monkeypatch, argv, key, msg):
    from assets.edit_cli import main

    _field_polygons(tmp_path, "alpha__c000_r001", [1, 2], monkeypatch)

    before = _edits_bytes(tmp_path)
    assert main([str(region), "--no-rebuild", "field", *argv]) == 2
    err = capsys.readouterr().err
    assert str(tmp_path / "edits.yaml") in err and key in err and msg in err, err
    assert "Traceback" not in err and len(err.splitlines()) == 1
    assert _edits_bytes(tmp_path) == before  # nothing written


def test_edit_cli_lists_known_crops_and_accepts_region_crops(region, tmp_path, capsys):
    from assets.edit_cli import main

    assert main([str(region), "--no-rebuild", "field", "--at", "500020", "4599980", "--crop", "oats"]) == 2
    err = capsys.readouterr().err
    for c in ("bare_soil", "corn", "cotton", "harvested", "soybean", "sugarcane", "wheat"):
        assert c in err
    # a crop declared in the region config (crops:) is known: oats with the wheat model family
    cfg = yaml.safe_load(region.read_text())
    cfg["crops"] = {"oats": {"row_spacing_m": 0.18, "plant_spacing_m": 0.03, "model": "wheat_v1"}}
    region.write_text(yaml.safe_dump(cfg))
    assert main([str(region), "--no-rebuild", "field", "--at", "500020", "4599980", "--crop", "oats"]) == 0
    assert load_edits(tmp_path / "edits.yaml").fields[0].crop == "oats"


def test_edit_cli_by_field_id_needs_the_tiles_field_polygons(region, tmp_path, capsys, monkeypatch):
    from assets.edit_cli import main

    monkeypatch.setenv("FARM_ARTIFACT_ROOT", str(tmp_path / "art"))
    before = _edits_bytes(tmp_path)
    assert main([str(region), "--no-rebuild", "field", "--tile", "alpha__c000_r001", "--field-id", "2",
                 "--crop", "corn"]) == 2
    err = capsys.readouterr().err
    assert "fields.0.field_id" in err and "no field polygons yet" in err and "materialise the tile first" in err
    assert _edits_bytes(tmp_path) == before


def test_edit_cli_field_id_checked_against_field_polygons(region, tmp_path, capsys, monkeypatch):
    """With the tile's field_polygons artifact present, an id that is not one of its fields is refused."""
    from assets.edit_cli import main

    _field_polygons(tmp_path, "alpha__c000_r001", [2, 5], monkeypatch)
    before = _edits_bytes(tmp_path)
    assert main([str(region), "--no-rebuild", "field", "--tile", "alpha__c000_r001", "--field-id", "9999",
                 "--crop", "corn"]) == 2
    err = capsys.readouterr().err
    assert "fields.0.field_id" in err and "has no field 9999" in err and "2, 5" in err
    assert _edits_bytes(tmp_path) == before
    assert main([str(region), "--no-rebuild", "field", "--tile", "alpha__c000_r001", "--field-id", "5",
                 "--crop", "corn"]) == 0
    assert load_edits(tmp_path / "edits.yaml").fields[0].field_id == 5


@pytest.mark.parametrize("doc, key", [
    ({"region": {"cluster_weights": [float("nan"), 1.0]}}, "region.cluster_weights.0"),
    ({"region": {"tree_spacing_m": float("inf")}}, "region.tree_spacing_m"),
    ({"fields": [{"at": [float("nan"), 4599980.0], "growth_stage": 2}]}, "fields.0.at.0"),
    ({"fields": [{"at": [500020.0, float("-inf")], "growth_stage": 2}]}, "fields.0.at.1"),
    ({"fields": [{"tile": "alpha__c000_r000", "field_id": 2, "plant_spacing_m": float("nan")}]},
     "fields.0.plant_spacing_m"),
    ({"fields": [{"tile": "alpha__c000_r000", "field_id": 2, "vitality_offset": float("nan")}]},
     "fields.0.vitality_offset"),
    ({"roads": [{"points": [[500010, 4599990], [float("nan"), 4599960]]}]}, "roads.0.points.1.0"),
    ({"roads": [{"points": [[500010, 4599990], [500040, 4599960]], "width_m": float("nan")}]}, "roads.0.width_m"),
])
def test_non_finite_numbers_refused_with_file_and_key(tmp_path, doc, key):
    p = tmp_path / "edits.yaml"
    p.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError) as ei:
        load_edits(p)
    assert str(p) in str(ei.value) and key in str(ei.value) and "finite number" in str(ei.value)


def test_tile_key_with_trailing_newline_refused(tmp_path):
    p = tmp_path / "edits.yaml"
    p.write_text(yaml.safe_dump({"fields": [{"tile": "alpha__c000_r000\n", "field_id": 2, "crop": "corn"}]}))
    with pytest.raises(ConfigError, match="fields.0.tile: .*not a tile key"):
        load_edits(p)


def test_pipeline_refuses_hand_edited_unknown_crop_naming_the_file(region, tmp_path):
    """What the assets read (assets.edits.region_edits) is checked against the crop table, so a
    hand-written ``crop: pineapple`` is a ConfigError naming the file, not a field without plants;
    a NaN is a ConfigError naming the file at load, not a trace in tree_points."""
    from assets.edits import region_edits

    cfg = load_region(region)
    (tmp_path / "edits.yaml").write_text(yaml.safe_dump(
        {"fields": [{"tile": "alpha__c000_r000", "field_id": 3, "crop": "pineapple"}]}))
    with pytest.raises(ConfigError, match=r"edits\.yaml: invalid edits: fields\.0\.crop: unknown crop 'pineapple'"):
        region_edits(cfg)
    (tmp_path / "edits.yaml").write_text("region: {cluster_weights: [.nan, 1.0]}\n")
    with pytest.raises(ConfigError, match=r"edits\.yaml: invalid edits: region\.cluster_weights\.0"):
        region_edits(cfg)
    # observing the edit sources stops with that one-line error too
    cat = RegionCatalog(region_configs=[str(region)])
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions(TILES, cat.tile_keys())
    with pytest.raises(ConfigError, match=r"edits\.yaml: invalid edits"):
        observe(EDIT_SOURCES, instance=inst, resources={"regions": cat})


def test_edit_cli_observation_is_quiet_unless_verbose(region, tmp_path, capfd, monkeypatch):
    from assets.edit_cli import main

    monkeypatch.setenv("DAGSTER_HOME", str(tmp_path / "dagster_home"))
    monkeypatch.setenv("FARM_ARTIFACT_ROOT", str(tmp_path / "art"))
    (tmp_path / "dagster_home").mkdir()
    assert main([str(region), "rebuild"]) == 0
    out, err = capfd.readouterr()
    assert "nothing to rebuild" in out
    assert " - DEBUG - " not in err and " - INFO - " not in err, err
    assert main([str(region), "-v", "rebuild"]) == 0
    assert " - DEBUG - " in capfd.readouterr().err


@pytest.fixture(scope="module")
def built_tile(tmp_path_factory):
    """A one-tile synthetic region materialised in a persistent DAGSTER_HOME that also holds the
    tiles of another region (as after run_sample.sh registered both bundled samples)."""
    import os

    from assets.definitions import TILE_JOB_NAME, build_defs
    from assets.registry import register_tiles

    d = tmp_path_factory.mktemp("built")
    cfg_path = tiny_edit_region(d, seed=11)
    other = _other_region(d)
    home, root = d / "dagster_home", d / "art"
    home.mkdir()
    old = os.environ.get("DAGSTER_HOME")
    os.environ["DAGSTER_HOME"] = str(home)
    try:
        with DagsterInstance.get() as inst:
            both = RegionCatalog(region_configs=[str(cfg_path), str(other)])
            register_tiles(inst, both, "tiny")
            register_tiles(inst, both, "other")
            defs = build_defs(regions=RegionCatalog(region_configs=[str(cfg_path)]),
                              io_manager=FarmArtifactIOManager(root=str(root)))
            res = defs.resolve_job_def(TILE_JOB_NAME).execute_in_process(
                partition_key="tiny__c000_r000", instance=inst, raise_on_error=False,
                run_config={"loggers": {"console": {"config": {"log_level": "ERROR"}}}})
            assert res.success
    finally:
        if old is None:
            os.environ.pop("DAGSTER_HOME", None)
        else:
            os.environ["DAGSTER_HOME"] = old
    return {"cfg": cfg_path, "home": home, "root": root, "key": "tiny__c000_r000"}


def test_readme_edit_flow_with_another_regions_tiles_rebuilds_the_tile(built_tile, capfd, monkeypatch):
    """The README's edit command, on an instance that also holds another region's tiles: rc 0,
    the edited tile's layout assets re-materialised (and only those), quietly."""
    import geopandas as gpd

    from assets.edit_cli import main

    monkeypatch.setenv("DAGSTER_HOME", str(built_tile["home"]))
    monkeypatch.setenv("FARM_ARTIFACT_ROOT", str(built_tile["root"]))
    key, root, cfg = built_tile["key"], built_tile["root"], str(built_tile["cfg"])
    plants = read_crop_instances(root / "crop_instances" / f"{key}.parquet")
    fid = int(plants["field_id"].value_counts().idxmax())
    ids = sorted(int(f) for f in gpd.read_parquet(root / "field_polygons" / f"{key}.parquet")["field_id"])

    def last_run(asset):
        with DagsterInstance.get() as inst:
            return inst.get_latest_materialization_event(AssetKey(asset)).run_id

    before = {a: last_run(a) for a in ("crop_instances", "strands", "field_subcategories", "tree_points")}
    # the field id is checked against the tile's field_polygons, the crop against the crop table
    assert main([cfg, "field", "--tile", key, "--field-id", "9999", "--crop", "corn"]) == 2
    assert f"has no field 9999; its fields (field_polygons): {', '.join(map(str, ids))}" in capfd.readouterr().err
    assert main([cfg, "field", "--tile", key, "--field-id", str(fid), "--crop", "pineapple"]) == 2
    assert "unknown crop 'pineapple'" in capfd.readouterr().err
    assert load_edits(built_tile["cfg"].parent / "edits.yaml").fields == ()

    assert main([cfg, "field", "--tile", key, "--field-id", str(fid), "--row-spacing", "0.9"]) == 0
    out, err = capfd.readouterr()
    assert f"  {key}: ok" in out, out + err
    assert " - DEBUG - " not in err and "Traceback" not in err, err
    after = {a: last_run(a) for a in before}
    assert after["crop_instances"] != before["crop_instances"] and after["strands"] != before["strands"]
    assert after["field_subcategories"] == before["field_subcategories"]  # a layout edit: no re-matching
    assert after["tree_points"] == before["tree_points"]
    edited = read_crop_instances(root / "crop_instances" / f"{key}.parquet")
    assert (edited["field_id"] == fid).sum() != (plants["field_id"] == fid).sum()


def test_edit_cli_rebuild_refuses_a_bad_hand_edit(region, tmp_path, capsys, monkeypatch):
    """After a hand edit, 'rebuild' checks the whole file (crops, tiles, points; field ids of the
    tiles that have field polygons) before observing anything."""
    from assets.edit_cli import main

    _field_polygons(tmp_path, "alpha__c000_r001", [1, 2], monkeypatch)
    monkeypatch.setenv("DAGSTER_HOME", str(tmp_path / "dagster_home"))
    (tmp_path / "dagster_home").mkdir()
    for entry, msg in [({"tile": "alpha__c000_r001", "field_id": 7, "crop": "corn"}, "fields.1.field_id: tile "
                        "alpha__c000_r001 has no field 7"),
                       ({"tile": "alpha__c000_r000", "field_id": 7, "crop": "pineapple"}, "fields.1.crop"),
                       ({"tile": "alpha__c005_r000", "field_id": 7, "crop": "corn"}, "fields.1.tile")]:
        # entry 0: a tile not materialised yet: its field id cannot be checked, and is not refused here
        (tmp_path / "edits.yaml").write_text(yaml.safe_dump(
            {"fields": [{"tile": "alpha__c001_r001", "field_id": 4, "row_spacing_m": 0.9}, entry]}))
        assert main([str(region), "rebuild"]) == 2
        err = capsys.readouterr().err
        assert msg in err and "edits.yaml" in err, err


def test_edit_cli_refuses_a_config_that_names_no_edits_file(tmp_path, capsys):
    """The pipeline reads only the edits file its config names: an edit written elsewhere and
    'rebuilt' would change nothing while reporting success (seen with the README's command on
    a bundled sample whose config named no edits file)."""
    from assets.edit_cli import main

    write_tif(tmp_path / "image.tif", np.full((3, 100, 100), 90, np.uint8))
    region = write_region(tmp_path, name="alpha", tile_size_m=50, halo_m=5)
    assert main([str(region), "--no-rebuild", "region", "--tree-count", "9"]) == 2
    err = capsys.readouterr().err
    assert str(region) in err and "names no edits file" in err and "edits: edits.yaml" in err
    assert not (tmp_path / "edits.yaml").exists()


@pytest.mark.parametrize("sample", ["naip_kansas", "synth_farm"])
def test_bundled_samples_name_their_edits_file(sample):
    from farm_pipeline.core.config import load_region

    cfg = load_region(Path(__file__).resolve().parents[2] / "data_samples" / sample / "region.yaml")
    assert cfg.edits_path and Path(cfg.edits_path).is_file()
    assert load_edits(cfg.edits_path).fields == ()

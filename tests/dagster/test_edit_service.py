"""The warm edit path (issue 19 item 4): ``assets.edit_service`` applies one-field edits in one
long-running process and re-materialises what they touch through Dagster.

Its artifacts are the bytes of a cold run of the tile with the same edits, its lineage is Dagster's
(the edited tile's scene assets get new data versions, the assets the edit does not reach keep
theirs), and a bad line is answered, not fatal.
"""

import hashlib
import io
import json

import pytest
from dagster import AssetKey, DagsterInstance

from resources import FarmArtifactIOManager, RegionCatalog
from tests.conftest import tiny_edit_region

KEY = "tiny__c000_r000"
_QUIET = {"loggers": {"console": {"config": {"log_level": "ERROR"}}}}


def _materialise(cfg_path, home, root):
    from assets.definitions import TILE_JOB_NAME, build_defs
    from assets.registry import register_tiles

    with DagsterInstance.from_config(str(home)) as inst:
        catalog = RegionCatalog(region_configs=[str(cfg_path)])
        register_tiles(inst, catalog, "tiny")
        defs = build_defs(regions=catalog, io_manager=FarmArtifactIOManager(root=str(root)))
        res = defs.resolve_job_def(TILE_JOB_NAME).execute_in_process(
            partition_key=KEY, instance=inst, raise_on_error=False, run_config=_QUIET)
        assert res.success


def _hashes(root):
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file() and not p.name.startswith(".")}


def _versions(home, assets):
    with DagsterInstance.from_config(str(home)) as inst:
        out = {}
        for a in assets:
            ev = inst.get_latest_materialization_event(AssetKey(a))
            out[a] = (ev.run_id, ev.asset_materialization.tags.get("dagster/data_version"))
        return out


SCENE = ["strands", "crop_instances", "tile_scene", "topdown_render", "tile_lod"]
UNTOUCHED = ["field_subcategories", "orientation_map", "tree_points", "road_edges", "imagery_tile"]


@pytest.fixture(scope="module")
def edited(tmp_path_factory):
    """A one-tile region materialised, then two layout edits of two fields (and three bad lines)
    through the service; the appearance curves cache is shared with the cold run, the memo is not."""
    import geopandas as gpd

    from assets.edit_service import EditService

    tmp = tmp_path_factory.mktemp("svc")
    d = tmp / "r"
    d.mkdir()
    cfg_path = tiny_edit_region(d, seed=11)
    home, root = tmp / "home", tmp / "art"
    home.mkdir()
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("DAGSTER_HOME", str(home))
        mp.setenv("FARM_REGIONS", str(cfg_path))  # the service sets it; restored after
        mp.setenv("FARM_ARTIFACT_ROOT", str(root))
        mp.setenv("FARM_CACHE_DIR", str(tmp / "cache"))
        mp.setenv("FARM_MEMO_DIR", str(tmp / "memo_warm"))
        mp.setenv("FARM_PLANT_MEMO", "1")  # what the service turns on
        mp.delenv("FARM_MEMO", raising=False)
        _materialise(cfg_path, home, root)
        polys = gpd.read_parquet(root / "field_polygons" / f"{KEY}.parquet")
        fids = [int(f) for f in polys.sort_values("area_m2", ascending=False)["field_id"].head(2)]
        before = _versions(home, SCENE + UNTOUCHED)
        with DagsterInstance.from_config(str(home)) as inst:
            svc = EditService(cfg_path, instance=inst)
            out = io.StringIO()
            rc = svc.serve([f"field --tile {KEY} --field-id {fids[0]} --row-spacing 0.9",
                            "field --tile nosuch__c000_r000 --field-id 1 --crop corn",  # refused, nothing written
                            "field --tile",                                              # malformed
                            f"field --tile {KEY} --field-id {fids[1]} --growth-stage 2",
                            "quit", f"field --tile {KEY} --field-id {fids[1]} --crop corn"], out=out)
        after = _versions(home, SCENE + UNTOUCHED)
    return dict(tmp=tmp, cfg=cfg_path, d=d, home=home, root=root, fids=fids, rc=rc, before=before, after=after,
                answers=[json.loads(ln) for ln in out.getvalue().splitlines()])


def test_warm_edits_answer_each_line_and_give_the_edited_assets_new_data_versions(edited):
    from farm_pipeline.editing import load_edits

    answers, fids = edited["answers"], edited["fids"]
    assert answers[0] == {"ready": True, "config": str(edited["cfg"].resolve())}
    assert [a["rc"] for a in answers[1:]] == [0, 2, 2, 0] and edited["rc"] == 1  # the line after "quit" is not run
    assert all(a["seconds"] > 0 and a["cpu_seconds"] > 0 for a in answers[1:])
    edits = load_edits(edited["d"] / "edits.yaml")
    assert [(f.field_id, f.row_spacing_m, f.growth_stage, f.crop) for f in edits.fields] == \
        [(fids[0], 0.9, None, None), (fids[1], None, 2, None)]
    # lineage: the scene assets of the tile were re-materialised with new data versions; what a
    # layout edit does not reach was not re-run
    before, after = edited["before"], edited["after"]
    for a in SCENE:
        assert after[a][0] != before[a][0] and after[a][1] != before[a][1], a
    for a in UNTOUCHED:
        assert after[a] == before[a], a
    # the per-field plant memo was written (the second edit re-placed one field from it)
    assert any((edited["tmp"] / "memo_warm").rglob("*"))


def test_warm_edits_give_the_bytes_of_a_cold_run(edited, monkeypatch):
    """A cold run of the tile with the same edits file, in a fresh instance and store, no memo."""
    tmp = edited["tmp"]
    home2, root2 = tmp / "home2", tmp / "art2"
    home2.mkdir()
    monkeypatch.setenv("FARM_ARTIFACT_ROOT", str(root2))
    monkeypatch.setenv("FARM_CACHE_DIR", str(tmp / "cache"))
    monkeypatch.setenv("FARM_MEMO", "0")
    monkeypatch.delenv("FARM_PLANT_MEMO", raising=False)
    _materialise(edited["cfg"], home2, root2)
    warm, cold = _hashes(edited["root"]), _hashes(root2)
    assert warm.keys() == cold.keys() and len(warm) > 20
    assert {k for k in warm if warm[k] != cold[k]} == set()


def test_service_refuses_a_config_it_cannot_read(tmp_path, capsys):
    from assets.edit_service import main

    assert main([str(tmp_path / "missing.yaml")]) == 2
    err = capsys.readouterr().err
    assert "missing.yaml" in err and "Traceback" not in err

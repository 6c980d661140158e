"""Rebuild only what changed: the schedule, the sensor and ``python -m assets.rebuild`` select the
tiles whose assets are missing or stale (code versions, upstream data, observed edits); with nothing
changed they launch nothing."""

import datetime as dt

import pytest
import yaml
from dagster import DagsterInstance, SkipReason, build_schedule_context, build_sensor_context

from resources import FarmArtifactIOManager, RegionCatalog

from tests.conftest import tiny_edit_region


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    from assets.definitions import TILE_JOB_NAME, build_defs
    from assets.registry import register_tiles

    d = tmp_path_factory.mktemp("rebuild")
    cfg_path = tiny_edit_region(d, seed=5)
    home = d / "home"
    home.mkdir()
    catalog = RegionCatalog(region_configs=[str(cfg_path)])
    defs = build_defs(regions=catalog, io_manager=FarmArtifactIOManager(root=str(d / "art")))
    inst = DagsterInstance.local_temp(str(home))
    keys = register_tiles(inst, catalog)
    assert keys == ["tiny__c000_r000"]
    from assets.rebuild import observe_edits

    # as run_region does: the edits are observed before the build, so the build records their versions
    assert observe_edits(inst, catalog, keys) == {keys[0]: ["field_crop_edits", "field_layout_edits", "tile_edits"]}
    res = defs.resolve_job_def(TILE_JOB_NAME).execute_in_process(
        partition_key=keys[0], instance=inst, raise_on_error=False,
        run_config={"loggers": {"console": {"config": {"log_level": "ERROR"}}}})
    assert res.success
    yield {"dir": d, "cfg": cfg_path, "catalog": catalog, "defs": defs, "instance": inst, "key": keys[0], "home": home}
    inst.dispose()


def _tick(built):
    from assets.schedules import regional_rebuild_schedule

    when = dt.datetime(2027, 3, 1, 2, 0, tzinfo=dt.timezone.utc)
    with build_schedule_context(instance=built["instance"], scheduled_execution_time=when,
                                resources={"regions": built["catalog"]},
                                repository_def=built["defs"].get_repository_def()) as ctx:
        return regional_rebuild_schedule(ctx)


def test_nothing_changed_launches_nothing_then_an_edit_selects_its_tile(built, capsys, monkeypatch):
    from assets.rebuild import observe_edits, tiles_to_rebuild

    inst, key = built["instance"], built["key"]
    # a fresh build: no edits changed, nothing missing or stale
    assert observe_edits(inst, built["catalog"], [key]) == {}  # unchanged edits write nothing
    assert tiles_to_rebuild(inst, [key], defs=built["defs"]) == {}
    res = _tick(built)
    assert isinstance(res, SkipReason) and "nothing changed" in res.skip_message  # 0 runs

    # the region sensor's first tick on an up-to-date region launches nothing either
    from assets.registry import region_tiles_sensor

    with build_sensor_context(instance=inst, resources={"regions": built["catalog"]},
                              repository_def=built["defs"].get_repository_def()) as sctx:
        sres = region_tiles_sensor(sctx)
    assert sres.run_requests == []

    # the dry-run CLI lists nothing
    monkeypatch.setenv("DAGSTER_HOME", str(built["home"]))
    monkeypatch.setenv("FARM_REGIONS", str(built["cfg"]))
    from assets import rebuild as rb

    monkeypatch.setattr("assets.definitions.defs", built["defs"])
    monkeypatch.setattr("assets.definitions.RESOURCES", dict(built["defs"].resources))
    assert rb.main([]) == 0
    assert "0 of 1 tile(s) to rebuild (dry run)" in capsys.readouterr().out

    # a layout edit of one field: the tile's strands and what follows are stale, the rest is not
    (built["dir"] / "edits.yaml").write_text(yaml.safe_dump(
        {"version": 1, "fields": [{"tile": key, "field_id": 1, "row_spacing_m": 0.9}]}))
    assert observe_edits(inst, built["catalog"], [key]) == {key: ["field_layout_edits"]}
    todo = tiles_to_rebuild(inst, [key], defs=built["defs"])
    assert list(todo) == [key]
    stale = todo[key][0]
    assert stale.startswith("stale: ") and "strands" in stale and "crop_instances" in stale
    assert "field_subcategories" not in stale and "tree_points" not in stale
    reqs = list(_tick(built))
    from assets.tile_batch import tiles_of_run_config

    assert [tiles_of_run_config(r.run_config) for r in reqs] == [[key]] and "2027-03" in reqs[0].run_key
    assert rb.main([]) == 0
    out = capsys.readouterr().out
    assert "1 of 1 tile(s) to rebuild (dry run)" in out and f"{key}: stale: " in out


def test_missing_partitions_are_selected(built):
    from assets.rebuild import tiles_to_rebuild

    inst = built["instance"]
    inst.add_dynamic_partitions("tiles", ["tiny__c009_r009"])
    todo = tiles_to_rebuild(inst, ["tiny__c009_r009"], defs=built["defs"])
    assert todo["tiny__c009_r009"][0].startswith("missing: imagery_tile")

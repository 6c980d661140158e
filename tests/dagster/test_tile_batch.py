"""``farm_tile_batch_job``: many tiles in one run (assets/tile_batch.py, issue 18 item 4).

One batch run of two tiles in one lane, the first of which fails for good in ``elevation_tile``
(an OSError on every try: retried by the tile job's retry policy, then given up): the second
tile's assets are all materialised under its own partition by the batch run, with data versions
that leave nothing stale, its checks evaluated, its artifacts the same bytes as a
``farm_tile_job`` run of it; the failing tile is retried, reported (its lane fails naming it,
its outcome event says why) and keeps what it did materialise.
"""

import hashlib
from pathlib import Path

import pytest
from dagster import AssetKey, DagsterEventType, DagsterInstance

KEYS = ["bat__c000_r000", "bat__c001_r000"]


@pytest.fixture(scope="module")
def region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("bat")
    write_synthetic_region(d, name="bat", seed=5, size_m=192, pixel_size=1.0, tile_size_m=96, halo_m=12)
    return d / "region.yaml"


def _resources(region, root):
    return {"regions": {"config": {"region_configs": [str(region)]}}, "io_manager": {"config": {"root": str(root)}}}


def _digests(root: Path, key: str) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file() and key in str(p) and not p.name.startswith(".")}


def test_batch_run_materialises_each_tile_under_its_partition_and_a_failing_tile_fails_alone(
        region, tmp_path, monkeypatch):
    import assets.ingest as ingest
    from assets.definitions import TILE_ASSET_KEYS, defs
    from assets.rebuild import tiles_to_rebuild
    from assets.tile_batch import BATCH_JOB_NAME, batch_run_config

    bad, good = KEYS
    tries = []
    real_read = ingest.read_tile_elevation

    def flaky_read(cfg, tile, crs):
        if tile.key == bad:
            tries.append(tile.key)
            raise OSError(f"DEM store unreachable for {tile.key}")
        return real_read(cfg, tile, crs)

    monkeypatch.setattr(ingest, "read_tile_elevation", flaky_read)
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions("tiles", KEYS)
    root = tmp_path / "batch"
    cfg = batch_run_config([bad, good], lanes=1, base={"resources": _resources(region, root)})
    res = defs.resolve_job_def(BATCH_JOB_NAME).execute_in_process(instance=inst, run_config=cfg, raise_on_error=False)

    # the bad tile: retried (1 + TILE_RETRY_POLICY's 2 retries), reported, its lane failed naming it
    assert not res.success
    assert len(tries) == 3
    failures = [e for e in res.all_events if e.is_step_failure]
    assert [e.step_key for e in failures] == ["tile_lane_0"]
    msg = failures[0].step_failure_data.user_failure_data.description
    assert msg.startswith("1 of 2 tile(s) failed") and bad in msg and "DEM store unreachable" in msg and good not in msg
    outcomes = {r.event_log_entry.dagster_event.event_specific_data.expectation_result.metadata["tile"].value:
                r.event_log_entry.dagster_event.event_specific_data.expectation_result
                for r in inst.get_records_for_run(res.run_id, of_type=DagsterEventType.STEP_EXPECTATION_RESULT).records}
    assert set(outcomes) == set(KEYS)
    assert outcomes[good].success and not outcomes[bad].success and "elevation_tile" in outcomes[bad].description
    assert inst.get_materialized_partitions(AssetKey("imagery_tile")) == {bad, good}  # what it did is kept

    # the good tile: every asset materialised by this run under its own partition, nothing stale
    for a in TILE_ASSET_KEYS:
        assert inst.get_materialized_partitions(a) >= {good}, a
        rec = inst.fetch_materializations(a, limit=5).records
        by_part = {r.partition_key: r for r in rec}
        assert by_part[good].run_id == res.run_id
        assert by_part[good].asset_materialization.tags.get("dagster/data_version")
    assert inst.get_materialized_partitions(AssetKey("tile_scene")) == {good}
    assert tiles_to_rebuild(inst, [good], defs=defs) == {}
    # lineage: every input event pointer of the good tile's materialisations is the real storage id
    # of that input's materialisation of the same tile (not the private instance's id)
    latest = {a.to_user_string(): {r.partition_key: r.storage_id for r in inst.fetch_materializations(a, limit=5).records}
              for a in TILE_ASSET_KEYS}
    pointers = 0
    for a in TILE_ASSET_KEYS:
        tags = {r.partition_key: r for r in inst.fetch_materializations(a, limit=5).records}[good] \
            .asset_materialization.tags
        for t, v in tags.items():
            dep = t.removeprefix("dagster/input_event_pointer/")
            if dep != t and dep in latest:
                assert v == str(latest[dep][good]), (a, dep, v)
                pointers += 1
    assert pointers >= len(TILE_ASSET_KEYS) - 1
    evals = [r.event_log_entry.dagster_event.event_specific_data
             for r in inst.get_records_for_run(res.run_id, of_type=DagsterEventType.ASSET_CHECK_EVALUATION).records]
    seen = [(c.asset_key.to_user_string(), c.check_name, c.partition, c.passed) for c in evals]
    n_checks = len(defs.resolve_job_def("farm_tile_job").asset_layer.asset_graph.asset_check_keys)
    good_checks = [c for c in evals if c.partition == good]
    assert len(good_checks) == n_checks and all(c.passed for c in good_checks), seen
    assert {c.partition for c in evals} <= {good, bad}, seen
    checks = [r for r in inst.get_records_for_run(res.run_id, of_type=DagsterEventType.ASSET_CHECK_EVALUATION).records
              if r.event_log_entry.dagster_event.event_specific_data.partition == good]
    # a check points at the materialisation of this run it checked (real storage ids, not the inner run's)
    target = checks[0].event_log_entry.dagster_event.event_specific_data
    checked = inst.fetch_materializations(target.asset_key, limit=5).records
    assert target.target_materialization_data.storage_id in {r.storage_id for r in checked}

    # the same bytes as a tile run of the good tile
    monkeypatch.setattr(ingest, "read_tile_elevation", real_read)
    ref_root = tmp_path / "ref"
    ref = DagsterInstance.ephemeral()
    ref.add_dynamic_partitions("tiles", KEYS)
    r = defs.resolve_job_def("farm_tile_job").execute_in_process(
        partition_key=good, instance=ref, raise_on_error=False,
        run_config={"resources": _resources(region, ref_root), "loggers": {"console": {"config": {"log_level": "ERROR"}}}})
    assert r.success
    got, want = _digests(root, good), _digests(ref_root, good)
    assert got and got == want


def test_batch_rejects_unregistered_tiles_before_running_any(region, tmp_path):
    from assets.definitions import defs
    from assets.tile_batch import BATCH_JOB_NAME, batch_run_config

    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions("tiles", KEYS[:1])
    cfg = batch_run_config([KEYS[0], "bat__c009_r009"], lanes=1, base={"resources": _resources(region, tmp_path)})
    res = defs.resolve_job_def(BATCH_JOB_NAME).execute_in_process(instance=inst, run_config=cfg, raise_on_error=False)
    assert not res.success
    (fail,) = [e for e in res.all_events if e.is_step_failure]
    assert "not registered" in fail.step_failure_data.user_failure_data.description
    assert "bat__c009_r009" in fail.step_failure_data.user_failure_data.description
    assert not inst.get_materialized_partitions(AssetKey("imagery_tile"))
    with pytest.raises(ValueError, match="once"):
        batch_run_config(["a", "a"])

"""``python -m assets.prune_runs``: old runs go, the runs that hold a partition's latest materialisation stay."""

from pathlib import Path

from dagster import (DagsterInstance, StaticPartitionsDefinition, asset, instance_for_test,
                     materialize)

from assets import prune_runs as pr

_parts = StaticPartitionsDefinition(["a", "b"])


@asset(partitions_def=_parts)
def thing(context) -> None:
    context.add_output_metadata({"n": 1})


@asset
def whole() -> None:
    return None


def _run(instance, key=None, asset_def=thing):
    res = materialize([asset_def], instance=instance, partition_key=key)
    assert res.success
    return res.run_id


def test_prune_keeps_latest_materialisations_and_deletes_superseded(tmp_path):
    with instance_for_test(temp_dir=str(tmp_path)) as instance:
        old_a1, old_a2 = _run(instance, "a"), _run(instance, "a")
        latest_a, latest_b = _run(instance, "a"), _run(instance, "b")
        w1, w2 = _run(instance, asset_def=whole), _run(instance, asset_def=whole)
        shard = Path(instance.event_log_storage.path_for_shard(old_a1))
        assert shard.exists()
        assert pr.protected_run_ids(instance) >= {latest_a, latest_b, w2}
        # nothing is old enough yet
        assert pr.prune_runs(instance, older_than_days=1) == []
        would = pr.prune_runs(instance, older_than_days=0, dry_run=True)
        assert sorted(would) == sorted([old_a1, old_a2, w1])
        assert instance.get_run_by_id(old_a1) is not None  # a dry run deletes nothing
        done = pr.prune_runs(instance, older_than_days=0, vacuum=True)
        assert sorted(done) == sorted(would)
        left = {r.run_id for r in instance.get_runs()}
        assert left == {latest_a, latest_b, w2}
        assert not shard.exists()  # the per-run SQLite file went with the run
        # the partitions still count as materialised (nothing is rebuilt because of the prune)
        mat = instance.get_materialized_partitions(thing.key)
        assert mat == {"a", "b"}
        assert pr.prune_runs(instance, older_than_days=0) == []


def test_prune_cli(tmp_path, monkeypatch, capsys):
    with instance_for_test(temp_dir=str(tmp_path)) as instance:
        _run(instance, "a"), _run(instance, "a")
    monkeypatch.setenv("DAGSTER_HOME", str(tmp_path))
    (tmp_path / "dagster.yaml").touch()
    assert pr.main(["--older-than-days", "0", "--dry-run"]) == 0
    assert "would delete 1 run(s)" in capsys.readouterr().out
    assert pr.main(["--older-than-days", "0"]) == 0
    assert "deleted 1 run(s)" in capsys.readouterr().out
    assert len(DagsterInstance.from_config(str(tmp_path)).get_runs()) == 1

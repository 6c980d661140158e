"""The ready-to-use configurations under deploy/, validated by Dagster's own config machinery
against farm_tile_job built with each executor (no cluster, broker or database needed)."""

import copy
import shutil
from pathlib import Path

import pytest
import yaml
from dagster import AssetSelection, DagsterInvalidConfigError, Definitions, define_asset_job, validate_run_config

REPO = Path(__file__).resolve().parents[2]
DEPLOY = REPO / "deploy"


def _load(name):
    return yaml.safe_load((DEPLOY / name).read_text())


def _tile_job_with(executor_def, name):
    from assets import definitions as d

    sel = getattr(d.farm_tile_job, "selection", None) or AssetSelection.assets(*d.TILE_ASSET_KEYS)
    job = define_asset_job(name, selection=sel, partitions_def=d.tiles_partitions, executor_def=executor_def)
    return Definitions(assets=d.ASSETS, asset_checks=d.CHECKS, jobs=[job], resources=d.RESOURCES).resolve_job_def(name)


def _executor_config(validated):
    """The executor's config of a validated run config (keyed by the executor's name)."""
    ((_name, body),) = validated["execution"].items()
    return body.get("config", body)


def _step_keys(job, cfg):
    from dagster._core.execution.api import create_execution_plan

    return {s.key for s in create_execution_plan(job, run_config=cfg).steps}


@pytest.fixture(autouse=True)
def _artifact_root_env(monkeypatch, tmp_path):
    # the configs read the artifact root from the environment (a ConfigMap / the worker's env)
    monkeypatch.setenv("FARM_ARTIFACT_ROOT", "s3://farm-scene/artifacts")


def test_k8s_run_config_validates_against_tile_job():
    from dagster_k8s import k8s_job_executor

    job = _tile_job_with(k8s_job_executor, "farm_tile_job_k8s")
    cfg = _load("k8s_run_config.yaml")
    res = validate_run_config(job, cfg)
    ex = _executor_config(res)
    assert ex["job_namespace"] == "farm-scene" and ex["max_concurrent"] == 4
    assert ex["step_k8s_config"]["container_config"]["resources"]["requests"]["cpu"] == "2"
    assert res["resources"]["io_manager"]["config"]["root"] == "s3://farm-scene/artifacts"
    from assets.definitions import defs

    # the plan has one step per tile asset, the same as the local farm_tile_job
    local = _step_keys(defs.resolve_job_def("farm_tile_job"), {})
    assert _step_keys(job, cfg) == local and {"imagery_tile", "elevation_tile"} <= local
    # the machinery really checks: a misspelt key or a wrong type is refused
    bad = copy.deepcopy(cfg)
    bad["execution"]["config"]["max_concurent"] = 4
    with pytest.raises(DagsterInvalidConfigError):
        validate_run_config(job, bad)
    bad = copy.deepcopy(cfg)
    bad["execution"]["config"]["env_config_maps"] = "farm-scene-env"
    with pytest.raises(DagsterInvalidConfigError):
        validate_run_config(job, bad)


def test_celery_run_config_validates_and_builds_the_worker_app():
    from dagster_celery import celery_executor
    from dagster_celery.cli import get_app, get_validated_config

    job = _tile_job_with(celery_executor, "farm_tile_job_celery")
    cfg = _load("celery_run_config.yaml")
    res = validate_run_config(job, cfg)
    assert _executor_config(res)["broker"] == "redis://127.0.0.1:6379/0"
    # the workers read the same file: dagster-celery's CLI accepts it and builds the Celery app
    path = str(DEPLOY / "celery_run_config.yaml")
    assert get_validated_config(path)["config_source"]["task_acks_late"] is True
    app = get_app(path)  # builds the app object; connects to nothing
    assert app.conf.broker_url == "redis://127.0.0.1:6379/0"
    assert app.conf.worker_prefetch_multiplier == 1
    bad = copy.deepcopy(cfg)
    bad["execution"]["config"]["retries"] = {"sometimes": {}}
    with pytest.raises(DagsterInvalidConfigError):
        validate_run_config(job, bad)


def test_dask_run_config_validates_against_the_dask_job():
    from deploy.dask_executor import DASK_JOB_NAME, dask_tile_job

    job = dask_tile_job()
    assert job.name == DASK_JOB_NAME and job.executor_def.name == "dask"
    cfg = _load("dask_run_config.yaml")
    res = validate_run_config(job, cfg)
    assert _executor_config(res)["cluster"] == {"existing": {"address": "tcp://127.0.0.1:8786"}}
    bad = copy.deepcopy(cfg)
    bad["execution"]["config"]["cluster"] = {"nowhere": {}}
    with pytest.raises(DagsterInvalidConfigError):
        validate_run_config(job, bad)


def test_postgres_instance_config_validates(tmp_path, monkeypatch):
    from dagster._core.instance.config import dagster_instance_config

    shutil.copy(DEPLOY / "dagster.postgres.yaml", tmp_path / "dagster.yaml")
    monkeypatch.setenv("DAGSTER_PG_URL", "postgresql+psycopg2://u:p@127.0.0.1:5432/db")
    cfg, _ = dagster_instance_config(str(tmp_path))
    raw = cfg["storage"]["postgres"]
    assert raw["postgres_url"] == {"env": "DAGSTER_PG_URL"}
    # dagster-postgres' own schema resolves it from the environment
    from dagster._config import process_config
    from dagster_postgres import DagsterPostgresStorage

    resolved = process_config(DagsterPostgresStorage.config_type(), raw)
    assert resolved.success and resolved.value["postgres_url"] == "postgresql+psycopg2://u:p@127.0.0.1:5432/db"
    limits = cfg["run_queue"]["tag_concurrency_limits"]
    assert {"key": "dagster/backfill", "limit": 1} in limits
    # the run-queue limits match the project-local instance
    local = yaml.safe_load((REPO / "dagster_home" / "dagster.yaml").read_text())
    assert local["run_queue"] == yaml.safe_load((DEPLOY / "dagster.postgres.yaml").read_text())["run_queue"]
    (tmp_path / "dagster.yaml").write_text("storage:\n  postgres:\n    postgres_uri: x\n")
    with pytest.raises(DagsterInvalidConfigError):
        dagster_instance_config(str(tmp_path))


def test_ci_services_script_is_idempotent_shell():
    import subprocess

    script = DEPLOY / "ci_services.sh"
    assert subprocess.run(["bash", "-n", str(script)], capture_output=True).returncode == 0
    text = script.read_text()
    assert "pg_ctlcluster" in text and "pg_isready" in text and "set -euo pipefail" in text

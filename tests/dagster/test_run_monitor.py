"""A run whose process is killed mid-run is marked failed (so the one-tile-run queue limit moves on)."""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from dagster import DagsterInstance, DagsterRunStatus, RunsFilter

from assets.run_monitor import fail_dead_runs, pid_alive, stale_runs_sensor

REPO = Path(__file__).resolve().parents[2]

_CHILD = r"""
import os, sys, time
from dagster import DagsterInstance, job, op
from dagster._core.events import EngineEventData
from assets.run_monitor import run_tags

mode = sys.argv[1]

@op
def slow(context):
    if mode == "engine":  # what the default run launcher's worker records
        context.instance.report_engine_event(f"Started process for run (pid: {os.getpid()}).", context.dagster_run,
                                             EngineEventData.in_process(os.getpid()))
    print("RUNNING", flush=True)
    time.sleep(120)

@job(tags={"farm/kind": "tile"})
def sleepy():
    slow()

sleepy.execute_in_process(instance=DagsterInstance.get(), tags=run_tags() if mode == "tags" else {})
"""


@pytest.fixture
def home(tmp_path, monkeypatch):
    h = tmp_path / "dagster_home"
    h.mkdir()
    shutil.copy(REPO / "dagster_home" / "dagster.yaml", h / "dagster.yaml")
    monkeypatch.setenv("DAGSTER_HOME", str(h))
    return h


def _killed_run(home: Path, mode: str) -> None:
    env = {**os.environ, "DAGSTER_HOME": str(home), "PYTHONPATH": str(REPO)}
    p = subprocess.Popen([sys.executable, "-c", _CHILD, mode], cwd=REPO, env=env, stdout=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "RUNNING"
    finally:
        p.send_signal(signal.SIGKILL)
        p.wait(timeout=30)


def test_project_instance_config_enables_run_monitoring(home):
    inst = DagsterInstance.from_config(str(home))
    assert inst.run_monitoring_enabled
    assert inst.run_monitoring_max_resume_run_attempts == 0
    assert inst.run_monitoring_start_timeout_seconds == 180 and inst.run_monitoring_cancel_timeout_seconds == 180


@pytest.mark.parametrize("name", ["dagster.postgres.yaml"])
def test_deploy_instance_configs_enable_run_monitoring(tmp_path, name):
    from dagster._core.instance.config import dagster_instance_config

    shutil.copy(REPO / "deploy" / name, tmp_path / "dagster.yaml")
    cfg, _ = dagster_instance_config(str(tmp_path))
    assert cfg["run_monitoring"]["enabled"] is True
    assert cfg["run_monitoring"]["max_resume_run_attempts"] == 0


@pytest.mark.parametrize("mode", ["tags", "engine"])
def test_killed_run_left_started_is_marked_failed(home, mode):
    _killed_run(home, mode)
    inst = DagsterInstance.get()
    (run,) = inst.get_runs()
    assert run.status == DagsterRunStatus.STARTED  # the defect: nothing else ever ends this run
    # a STARTED run whose process is alive is left alone
    live = subprocess.Popen(["sleep", "60"])
    try:
        from dagster._core.test_utils import create_run_for_test

        other = create_run_for_test(inst, job_name="other", status=DagsterRunStatus.STARTED,
                                    tags={"farm/pid": str(live.pid), "farm/host": socket.gethostname()})
        assert inst.get_run_by_id(other.run_id).status == DagsterRunStatus.STARTED
        assert fail_dead_runs(inst) == [run.run_id]
        assert inst.get_run_by_id(run.run_id).status == DagsterRunStatus.FAILURE
        assert inst.get_run_by_id(other.run_id).status == DagsterRunStatus.STARTED
        assert fail_dead_runs(inst) == []
    finally:
        live.kill()
        live.wait()
    assert not inst.get_runs(filters=RunsFilter(statuses=[DagsterRunStatus.STARTED], tags={"farm/kind": "tile"}))


def test_sensor_marks_dead_runs_failed(home):
    from dagster import build_sensor_context

    _killed_run(home, "tags")
    inst = DagsterInstance.get()
    res = stale_runs_sensor(build_sensor_context(instance=inst))
    assert "1 dead run" in str(res.skip_message if hasattr(res, "skip_message") else res)
    assert inst.get_runs()[0].status == DagsterRunStatus.FAILURE


def test_pid_alive():
    assert pid_alive(os.getpid())
    p = subprocess.Popen(["true"])
    p.wait()
    assert not pid_alive(p.pid)

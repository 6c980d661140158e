"""Runs left STARTED by a dead process are marked failed, so the run queue moves on.

A run whose process is killed (SIGKILL, the OOM killer, a full disk) stays ``STARTED`` in
the instance forever, and with the run queue's limit of one ``farm/kind=tile`` run
(``dagster_home/dagster.yaml``) it blocks every queued tile run: sensor, schedule and UI
backfills alike.  Dagster's run monitoring (``run_monitoring:`` in the instance config,
enabled in every instance config of this project) fails runs stuck in STARTING or
CANCELING and runs over ``max_runtime_seconds``, but the default run launcher cannot check
whether a STARTED run's worker is alive, and runs executed in-process by
``python -m assets.run_region`` are never seen by a launcher at all.  So this module adds
the missing check:

* every run ``run_region`` executes carries the tags ``farm/pid`` and ``farm/host`` (the
  process that runs it);
* a run launched by the default run launcher records its worker's pid in the engine event
  "Started process for run (pid: N)";
* :func:`fail_dead_runs` marks failed each STARTED run whose pid is not a live process on
  this host (``instance.report_run_failed``).  It runs when ``run_region`` starts and every
  minute in the ``stale_runs_sensor`` (on by default; it needs ``dagster-daemon``).

A pid without a host (the engine event) is trusted only on a local instance (sqlite
storage and the default run launcher, so every worker ran on this machine).  Runs on other
hosts (Kubernetes, celery, dask workers) are left to Dagster's run monitoring.
"""

from __future__ import annotations

import os
import re
import socket

from dagster import DefaultSensorStatus, SensorEvaluationContext, SkipReason, sensor

__all__ = ["PID_TAG", "HOST_TAG", "run_tags", "worker_pid", "pid_alive", "fail_dead_runs", "stale_runs_sensor"]

PID_TAG = "farm/pid"
HOST_TAG = "farm/host"
_STARTED_RE = re.compile(r"Started process for run \(pid: (\d+)\)")


def run_tags() -> dict[str, str]:
    """Tags naming the process that executes a run in-process (see module docstring)."""
    return {PID_TAG: str(os.getpid()), HOST_TAG: socket.gethostname()}


def _local_instance(instance) -> bool:
    from dagster._core.launcher import DefaultRunLauncher
    from dagster._core.storage.runs import InMemoryRunStorage, SqliteRunStorage

    run_storage = getattr(instance, "_run_storage", None)
    inner = getattr(run_storage, "_storage", None)  # LegacyRunStorage wrapper of a single storage
    run_storage = getattr(inner, "_run_storage", run_storage)
    return isinstance(instance.run_launcher, DefaultRunLauncher) and isinstance(run_storage, (SqliteRunStorage, InMemoryRunStorage))


def worker_pid(instance, run) -> tuple[int | None, str | None]:
    """(pid, host) of the process executing ``run``; host None when only the pid is known."""
    tags = run.tags or {}
    if PID_TAG in tags:
        try:
            return int(tags[PID_TAG]), tags.get(HOST_TAG)
        except ValueError:
            return None, None
    from dagster import DagsterEventType

    for rec in instance.all_logs(run.run_id, of_type=DagsterEventType.ENGINE_EVENT):
        m = _STARTED_RE.search(rec.message or "")
        if m:
            return int(m.group(1)), None
    return None, None


def pid_alive(pid: int) -> bool:
    """Whether ``pid`` is a running process on this host (a zombie counts as dead)."""
    if pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:
        with open(f"/proc/{pid}/stat") as fh:
            state = fh.read().rsplit(")", 1)[1].split()[0]
        return state not in ("Z", "X")
    except (OSError, IndexError):
        return True


def fail_dead_runs(instance, host: str | None = None) -> list[str]:
    """Mark failed every STARTED run whose process is dead on this host; return their run ids."""
    from dagster import DagsterRunStatus, RunsFilter

    host = host or socket.gethostname()
    local = None
    failed = []
    for rec in instance.get_run_records(filters=RunsFilter(statuses=[DagsterRunStatus.STARTED])):
        run = rec.dagster_run
        pid, run_host = worker_pid(instance, run)
        if pid is None or pid == os.getpid():
            continue
        if run_host is None:
            local = _local_instance(instance) if local is None else local
            if not local:
                continue
        elif run_host != host:
            continue
        if pid_alive(pid):
            continue
        fresh = instance.get_run_by_id(run.run_id)
        if fresh is None or fresh.status != DagsterRunStatus.STARTED:
            continue
        instance.report_run_failed(fresh, f"Run worker process {pid} on {host} is gone (killed or crashed) while the "
                                          "run was STARTED; marked failed so queued runs can start.")
        failed.append(run.run_id)
    return failed


@sensor(minimum_interval_seconds=60, default_status=DefaultSensorStatus.RUNNING,
        description="Marks failed every STARTED run whose worker process died on this host (kill -9, OOM), "
                    "so the run queue's one-tile-run limit does not block queued runs forever.")
def stale_runs_sensor(context: SensorEvaluationContext):
    ids = fail_dead_runs(context.instance)
    if ids:
        context.log.warning(f"marked {len(ids)} run(s) with a dead worker failed: {', '.join(ids)}")
    return SkipReason(f"{len(ids)} dead run(s) marked failed" if ids else "no STARTED run with a dead worker")


SENSORS = [stale_runs_sensor]

# Dagster instance on PostgreSQL (run, event-log and schedule storage in one database), for a
# deployment where the webserver, the daemon and the workers share one instance.
#
#   cp deploy/dagster.postgres.yaml "$DAGSTER_HOME/dagster.yaml"
#   export DAGSTER_PG_URL=postgresql+psycopg2://USER:PASSWORD@HOST:5432/DB
#
# Use the explicit postgresql+psycopg2:// scheme (dagster-postgres 0.29.27 with sqlalchemy 2.0.x;
# see ../shared/ENVIRONMENT.md).  Tested by tests/test_postgres.py against the image's PostgreSQL 15
# (deploy/ci_services.sh starts it).
storage:
  postgres:
    postgres_url:
      env: DAGSTER_PG_URL

# the same run-queue limits as the project-local instance (dagster_home/dagster.yaml):
# a backfill of every tile runs one tile at a time, each run at most 2 steps at once.
# Raise them with the cores you have (e.g. max_concurrent_runs = workers, and drop the
# per-tag limits) when runs go to Kubernetes pods or celery/dask workers.
run_queue:
  max_concurrent_runs: 2
  tag_concurrency_limits:
    - key: dagster/backfill
      limit: 1
    - key: farm/kind
      value: tile
      limit: 1

# Run monitoring (run by dagster-daemon): a run stuck in STARTING or CANCELING for 3 minutes, or
# running for more than 6 hours, is marked failed, so a dead run cannot hold the one farm/kind=tile
# slot above for ever. The default run launcher can neither check a STARTED run's worker nor
# resume a run (hence max_resume_run_attempts: 0). For a worker killed mid-run (kill -9, OOM),
# the code location's stale_runs_sensor and `python -m assets.run_region` (assets/run_monitor.py)
# mark failed every STARTED run_region run whose process is dead on its host (tags farm/pid and
# farm/host); a default-launcher run on this shared instance is failed after max_runtime_seconds.
# With a launcher that checks its workers (K8sRunLauncher, the Helm chart's runMonitoring),
# a dead worker is detected within poll_interval_seconds.
run_monitoring:
  enabled: true
  start_timeout_seconds: 180
  cancel_timeout_seconds: 180
  max_runtime_seconds: 21600
  max_resume_run_attempts: 0
  poll_interval_seconds: 60

telemetry:
  enabled: false

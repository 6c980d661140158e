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

telemetry:
  enabled: false

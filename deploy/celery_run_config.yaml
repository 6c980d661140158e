# Run configuration of farm_tile_job for dagster-celery's celery_executor: each step is a Celery
# task on a queue; any number of `dagster-celery worker` processes on any machines take them.
#
#   redis-server --bind 127.0.0.1 --port 6379 --daemonize yes        # Debian: apt-get install redis-server
#   dagster-celery worker start -A dagster_celery.app -y deploy/celery_run_config.yaml --name w1 -- --concurrency 2
#
# The workers read the broker and backend from this same file (its execution.config section).
# Every worker needs this repository importable, the same DAGSTER_HOME (PostgreSQL storage:
# deploy/dagster.postgres.yaml) and the same artifact root (a shared folder or an fsspec URI
# such as s3://bucket/prefix).  Validated against farm_tile_job by tests/test_deploy_configs.py.
execution:
  config:
    broker: redis://127.0.0.1:6379/0
    backend: redis://127.0.0.1:6379/1
    include: []
    config_source:
      worker_prefetch_multiplier: 1     # tile steps are long: take one task at a time
      task_acks_late: true              # a worker that dies gives its step back
      broker_connection_retry_on_startup: true
    # no `retries:` here: dagster-celery's worker CLI (-y this file) accepts only broker, backend,
    # include and config_source; step retries are enabled by default
resources:
  io_manager:
    config:
      root:
        env: FARM_ARTIFACT_ROOT
loggers:
  console:
    config:
      log_level: INFO

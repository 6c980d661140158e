# Project-local Dagster instance: sqlite storage under this folder, no server needed.
# Runs launched from the UI (backfills of all tiles) are queued, at most 2 at a time,
# so a 2-core machine is not oversubscribed.
run_queue:
  max_concurrent_runs: 2
  # Each run's executor runs at most 2 steps at once (assets/definitions.py), so one tile run
  # can keep both cores busy: a UI backfill of every tile runs one tile at a time, and so do
  # the farm_tile_job runs of the schedule and the sensor (tag farm/kind=tile).
  tag_concurrency_limits:
    - key: dagster/backfill
      limit: 1
    - key: farm/kind
      value: tile
      limit: 1
# Run monitoring (run by dagster-daemon): a run stuck in STARTING or CANCELING for 3 minutes, or
# running for more than 6 hours, is marked failed, so a dead run cannot hold the one farm/kind=tile
# slot above for ever. The default run launcher can neither check a STARTED run's worker nor
# resume a run (hence max_resume_run_attempts: 0); for a worker killed mid-run (kill -9, OOM) the
# code location's stale_runs_sensor and `python -m assets.run_region` (assets/run_monitor.py) mark
# failed every STARTED run whose process is dead on this host.
run_monitoring:
  enabled: true
  start_timeout_seconds: 180
  cancel_timeout_seconds: 180
  max_runtime_seconds: 21600
  max_resume_run_attempts: 0
  poll_interval_seconds: 60
telemetry:
  enabled: false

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
telemetry:
  enabled: false

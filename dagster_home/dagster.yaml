# Project-local Dagster instance: sqlite storage under this folder, no server needed.
# Runs launched from the UI (backfills of all tiles) are queued, at most 2 at a time,
# so a 2-core machine is not oversubscribed.
run_queue:
  max_concurrent_runs: 2
telemetry:
  enabled: false

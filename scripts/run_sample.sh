#!/usr/bin/env bash
# Run the main job on the bundled sample regions (data_samples/*/region.yaml):
# registers their tiles as Dagster partitions and materialises every asset of every tile.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup_env.sh
export DAGSTER_HOME="${DAGSTER_HOME:-$PWD/dagster_home}"
export EGL_PLATFORM="${EGL_PLATFORM:-surfaceless}"
exec .venv/bin/python -m assets.run_region "$@"

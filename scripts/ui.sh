#!/usr/bin/env bash
# Open the Dagster UI on the project-local instance: http://127.0.0.1:3000
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup_env.sh
export DAGSTER_HOME="${DAGSTER_HOME:-$PWD/dagster_home}"
export EGL_PLATFORM="${EGL_PLATFORM:-surfaceless}"
exec .venv/bin/dagster dev -h 127.0.0.1 -p "${PORT:-3000}"

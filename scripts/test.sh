#!/usr/bin/env bash
# Run the test suite (creates the environment first if it is missing).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup_env.sh
export EGL_PLATFORM="${EGL_PLATFORM:-surfaceless}"
exec .venv/bin/python -m pytest -q "$@"

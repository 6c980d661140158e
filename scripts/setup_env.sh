#!/usr/bin/env bash
# Create (or refresh) the project's virtual environment in .venv. Idempotent and quick when
# nothing changed: it reinstalls only when requirements.lock or pyproject.toml is newer.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-}
if [ -z "$PY" ]; then
  if command -v python3.11 >/dev/null 2>&1; then PY=python3.11; else PY=python3; fi
fi
stamp=.venv/.farm-installed
if [ ! -x .venv/bin/python ] || [ ! -f "$stamp" ] || [ requirements.lock -nt "$stamp" ] || [ pyproject.toml -nt "$stamp" ]; then
  echo "setting up .venv (first time: a few minutes) ..."
  "$PY" -m venv .venv
  .venv/bin/pip install -q --disable-pip-version-check -r requirements.lock
  .venv/bin/pip install -q --disable-pip-version-check --no-deps --no-build-isolation -e .
  touch "$stamp"
fi
# Node packages of the web viewer and glTF validation (optional: skipped without npm).
if [ -f viewer/package-lock.json ] && command -v npm >/dev/null 2>&1; then
  if [ ! -d viewer/node_modules ] || [ viewer/package-lock.json -nt viewer/node_modules ]; then
    (cd viewer && npm ci --no-audit --no-fund --loglevel=error) || echo "warning: npm ci failed; viewer tests will skip"
  fi
fi

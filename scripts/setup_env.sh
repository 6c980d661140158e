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
  # The CUDA build of torch that torchvision/segment-anything need brings ~5 GB of nvidia
  # libraries; the install needs ~12 GB free at its peak. Say so before pip fails half-way.
  avail_kb=$(df -Pk . | awk 'NR==2 {print $4}')
  echo "free disk here: $((avail_kb / 1024 / 1024)) GiB"
  if [ "${avail_kb:-0}" -lt $((12 * 1024 * 1024)) ]; then
    echo "warning: less than 12 GiB free; the environment install may run out of disk" >&2
  fi
  "$PY" -m venv .venv
  # --no-cache-dir: no second copy of the ~3 GB of downloaded wheels in pip's cache.
  .venv/bin/pip install -q --no-cache-dir --disable-pip-version-check -r requirements.lock
  .venv/bin/pip install -q --no-cache-dir --disable-pip-version-check --no-deps --no-build-isolation -e .
  touch "$stamp"
fi
# Node packages of the web viewer and glTF validation (optional: skipped without npm).
if [ -f viewer/package-lock.json ] && command -v npm >/dev/null 2>&1; then
  if [ ! -d viewer/node_modules ] || [ viewer/package-lock.json -nt viewer/node_modules ]; then
    (cd viewer && npm ci --no-audit --no-fund --loglevel=error) || echo "warning: npm ci failed; viewer tests will skip"
  fi
fi

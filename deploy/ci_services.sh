#!/usr/bin/env bash
# Start the services the test suite needs; idempotent (safe to call again, quick when running).
#
#   PostgreSQL 15 (the image's Debian cluster 15/main) on 127.0.0.1:5432, with a role that may
#   create databases: tests/test_postgres.py makes a fresh database per run and drops it.
#   Role, password and database default to farm / farm / farm_dagster (CI only; override with
#   FARM_PG_USER, FARM_PG_PASSWORD, FARM_PG_DB).  The matching instance URL is printed:
#   export DAGSTER_PG_URL=postgresql+psycopg2://farm:farm@127.0.0.1:5432/farm_dagster
#
# The browser test needs chromium (.ci/run installs it) and nothing else; the distributed test
# starts its own dask cluster.  Without PostgreSQL binaries this script says so and exits 0 (the
# Postgres test then skips with that reason).  Must run as root (or as the cluster owner).
set -euo pipefail

PG_VERSION=${PG_VERSION:-15}
PG_CLUSTER=${PG_CLUSTER:-main}
PG_PORT=${PG_PORT:-5432}
PG_USER=${FARM_PG_USER:-farm}
PG_PASSWORD=${FARM_PG_PASSWORD:-farm}
PG_DB=${FARM_PG_DB:-farm_dagster}

if ! command -v pg_ctlcluster >/dev/null 2>&1 || [ ! -x "/usr/lib/postgresql/$PG_VERSION/bin/postgres" ]; then
  echo "ci_services: PostgreSQL $PG_VERSION is not installed; the PostgreSQL tests will skip"
  exit 0
fi

as_postgres() {
  if [ "$(id -un)" = postgres ]; then "$@"; else runuser -u postgres -- "$@"; fi
}

if ! pg_lsclusters -h 2>/dev/null | awk -v v="$PG_VERSION" -v c="$PG_CLUSTER" '$1==v && $2==c {print $4}' | grep -q online; then
  echo "ci_services: starting PostgreSQL $PG_VERSION/$PG_CLUSTER"
  pg_ctlcluster "$PG_VERSION" "$PG_CLUSTER" start
fi

for _ in $(seq 1 60); do
  if pg_isready -q -h 127.0.0.1 -p "$PG_PORT"; then break; fi
  sleep 0.5
done
if ! pg_isready -q -h 127.0.0.1 -p "$PG_PORT"; then
  echo "ci_services: PostgreSQL did not come up on 127.0.0.1:$PG_PORT" >&2
  tail -n 20 "/var/log/postgresql/postgresql-$PG_VERSION-$PG_CLUSTER.log" >&2 || true
  exit 1
fi

# role and database, created once (names are plain identifiers: checked before use)
for v in "$PG_USER" "$PG_DB"; do
  if ! [[ "$v" =~ ^[a-z_][a-z0-9_]*$ ]]; then echo "ci_services: bad identifier '$v'" >&2; exit 2; fi
done
if [[ "$PG_PASSWORD" == *"'"* ]]; then echo "ci_services: the password must not contain a quote" >&2; exit 2; fi
psql_admin() { as_postgres psql -v ON_ERROR_STOP=1 -p "$PG_PORT" -qAt "$@"; }
if [ "$(psql_admin -c "SELECT 1 FROM pg_roles WHERE rolname = '$PG_USER'")" != 1 ]; then
  psql_admin -c "CREATE ROLE $PG_USER LOGIN CREATEDB PASSWORD '$PG_PASSWORD'"
else
  psql_admin -c "ALTER ROLE $PG_USER LOGIN CREATEDB PASSWORD '$PG_PASSWORD'"
fi
if [ "$(psql_admin -c "SELECT 1 FROM pg_database WHERE datname = '$PG_DB'")" != 1 ]; then
  psql_admin -c "CREATE DATABASE $PG_DB OWNER $PG_USER"
fi

echo "ci_services: PostgreSQL $PG_VERSION ready: postgresql+psycopg2://$PG_USER:***@127.0.0.1:$PG_PORT/$PG_DB"

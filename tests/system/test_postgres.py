"""Instance storage on a real PostgreSQL (dagster-postgres), end to end.

Uses the image's PostgreSQL 15 on 127.0.0.1:5432 (started by deploy/ci_services.sh, which this
test runs itself when the server does not answer).  A fresh database per run, dropped at the end.
The instance is loaded from deploy/dagster.postgres.yaml (the shipped config) with
DAGSTER_PG_URL pointing at that database; two partitions of the ingestion assets are
materialised and their runs and materialisation events are read back through a second instance
and straight from the PostgreSQL tables.
"""

import glob
import os
import shutil
import subprocess
import uuid
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
PG_USER = os.environ.get("FARM_PG_USER", "farm")
PG_PASSWORD = os.environ.get("FARM_PG_PASSWORD", "farm")
PG_HOST, PG_PORT = "127.0.0.1", int(os.environ.get("PG_PORT", "5432"))
PG_ADMIN_DB = os.environ.get("FARM_PG_DB", "farm_dagster")


def _connect(db):
    import psycopg2

    return psycopg2.connect(host=PG_HOST, port=PG_PORT, user=PG_USER, password=PG_PASSWORD, dbname=db,
                            connect_timeout=5)


def _server_ready() -> bool:
    try:
        _connect(PG_ADMIN_DB).close()
        return True
    except Exception:
        return False


@pytest.fixture(scope="module")
def pg_database():
    pytest.importorskip("dagster_postgres", reason="dagster-postgres is not installed")
    pytest.importorskip("psycopg2", reason="psycopg2 is not installed")
    if not _server_ready():
        if not glob.glob("/usr/lib/postgresql/*/bin/postgres") or not shutil.which("pg_ctlcluster"):
            pytest.skip("PostgreSQL binaries are not installed (Debian postgresql-15)")
        if os.geteuid() != 0:
            pytest.skip("PostgreSQL is installed but not running, and starting it needs root: "
                        "run deploy/ci_services.sh first")
        r = subprocess.run(["bash", str(REPO / "deploy" / "ci_services.sh")], capture_output=True, text=True,
                           timeout=120)
        assert r.returncode == 0, f"deploy/ci_services.sh failed:\n{r.stdout}\n{r.stderr}"
        assert _server_ready(), f"PostgreSQL still does not answer after deploy/ci_services.sh:\n{r.stdout}"
    name = f"farm_test_{uuid.uuid4().hex[:10]}"
    conn = _connect(PG_ADMIN_DB)
    conn.autocommit = True
    with conn.cursor() as cur:
        cur.execute(f"CREATE DATABASE {name}")
    try:
        yield f"postgresql+psycopg2://{PG_USER}:{PG_PASSWORD}@{PG_HOST}:{PG_PORT}/{name}", name
    finally:
        with conn.cursor() as cur:
            cur.execute(f"DROP DATABASE IF EXISTS {name} WITH (FORCE)")
        conn.close()


@pytest.fixture(scope="module")
def region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("pg_region")
    write_synthetic_region(d, name="pg_synth", seed=4, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    return d / "region.yaml"


def test_postgres_instance_materialise_and_read_back(pg_database, region, tmp_path, monkeypatch):
    from dagster import AssetKey, DagsterInstance, DagsterRunStatus, materialize

    from assets.ingest import elevation_tile, imagery_tile
    from assets.partitions import TILES
    from resources import FarmArtifactIOManager, RegionCatalog

    url, dbname = pg_database
    home = tmp_path / "home"
    home.mkdir()
    shutil.copy(REPO / "deploy" / "dagster.postgres.yaml", home / "dagster.yaml")
    monkeypatch.setenv("DAGSTER_PG_URL", url)

    catalog = RegionCatalog(region_configs=[str(region)])
    keys = catalog.tile_keys()
    chosen = [keys[0], keys[3]]
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    with DagsterInstance.from_config(str(home)) as instance:
        from dagster_postgres import PostgresEventLogStorage, PostgresRunStorage

        assert isinstance(instance.run_storage, PostgresRunStorage)
        assert isinstance(instance.event_log_storage, PostgresEventLogStorage)
        instance.add_dynamic_partitions(TILES, keys)
        run_ids = []
        for key in chosen:
            res = materialize([imagery_tile, elevation_tile], partition_key=key, instance=instance,
                              resources={"regions": catalog, "io_manager": io})
            assert res.success
            run_ids.append(res.run_id)

    # a second instance on the same database sees everything (nothing was kept in memory)
    with DagsterInstance.from_config(str(home)) as again:
        assert set(again.get_dynamic_partitions(TILES)) == set(keys)
        for rid in run_ids:
            assert again.get_run_by_id(rid).status == DagsterRunStatus.SUCCESS
        for name in ("imagery_tile", "elevation_tile"):
            assert again.get_materialized_partitions(AssetKey(name)) == set(chosen)
        recs = again.fetch_materializations(AssetKey("imagery_tile"), limit=10).records
        by_part = {r.partition_key: r for r in recs}
        assert set(by_part) == set(chosen)
        for key in chosen:
            md = by_part[key].asset_materialization.metadata
            assert md["tile"].value == key
            assert md["path"].value.endswith(f"imagery_tile/{key}.tif")
            assert "data:image/jpeg;base64" in md["preview"].value
            assert (tmp_path / "art" / "imagery_tile" / f"{key}.tif").exists()

    # and the rows are really in PostgreSQL
    conn = _connect(dbname)
    try:
        with conn.cursor() as cur:
            cur.execute("SELECT count(*) FROM event_logs WHERE dagster_event_type = 'ASSET_MATERIALIZATION' "
                        "AND asset_key = %s", ('["imagery_tile"]',))
            assert cur.fetchone()[0] == 2
            cur.execute("SELECT count(*) FROM runs WHERE run_id = ANY(%s)", (run_ids,))
            assert cur.fetchone()[0] == 2
    finally:
        conn.close()

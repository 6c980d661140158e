"""The one atomic writer (farm_pipeline.core.atomic) and the storage defects of the reliability probe.

* concurrent writers of the same artifact never delete each other's live temporary files
  (the probe saw 50-60 % of concurrent GeoTIFF/Parquet writes of one key fail);
* artifacts and edits files get ordinary permissions (umask), not mkstemp's 0600, and a
  rewritten edits file keeps its mode;
* partition keys with a final newline or ``..`` never become paths (IO manager,
  fidelity_summary).
"""

import json
import os
import stat
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from farm_pipeline.core import atomic
from farm_pipeline.core.atomic import atomic_path, clean_stale_temps, temp_name, write_bytes_atomic

REPO = Path(__file__).resolve().parents[3]


@pytest.fixture
def umask022():
    old = os.umask(0o022)
    try:
        yield
    finally:
        os.umask(old)


def _mode(p) -> int:
    return stat.S_IMODE(os.stat(p).st_mode)


# ------------------------------------------------------------------ the helper


def test_temp_names_are_unique_hidden_and_carry_the_writer(tmp_path):
    a, b = temp_name("x.tif", ".tif.tmp"), temp_name("x.tif", ".tif.tmp")
    assert a != b and a.startswith(".x.tif.") and a.endswith(".tif.tmp")
    assert f".{os.getpid()}." in a


def test_failed_write_leaves_nothing(tmp_path):
    target = tmp_path / "a.bin"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_bytes(b"half")
            raise RuntimeError("boom")
    assert target.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.bin"]


def test_live_writers_temp_survives_stale_ones_go(tmp_path):
    """Only provably stale temporaries are cleaned: a dead pid on this host, or old and foreign."""
    target = tmp_path / "k.parquet"
    live = tmp_path / temp_name("k.parquet", ".parquet.tmp")  # this (live) process
    live.write_bytes(b"live")
    # a live process of another user or of ours: pid 1 always exists
    other_live = tmp_path / live.name.replace(f".{os.getpid()}.", ".1.")
    other_live.write_bytes(b"live too")
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    dead_tmp = tmp_path / live.name.replace(f".{os.getpid()}.", f".{dead.pid}.")
    dead_tmp.write_bytes(b"dead")
    foreign_new = tmp_path / ".k.parquet.otherhost.123.0123456789ab.parquet.tmp"
    foreign_new.write_bytes(b"?")
    foreign_old = tmp_path / ".k.parquet.otherhost.124.0123456789ab.parquet.tmp"
    foreign_old.write_bytes(b"?")
    legacy_old = tmp_path / ".k.parquet.abc_xyz.parquet.tmp"  # mkstemp name of the old helper
    legacy_old.write_bytes(b"?")
    old = time.time() - 2 * atomic.STALE_AGE_S
    os.utime(foreign_old, (old, old))
    os.utime(legacy_old, (old, old))
    assert clean_stale_temps(target) == 3
    left = {p.name for p in tmp_path.iterdir()}
    assert left == {live.name, other_live.name, foreign_new.name}


def test_two_processes_write_the_same_geotiff_and_parquet_key(tmp_path):
    """Two processes write the same GeoTIFF and the same GeoParquet key many times at once:
    no write fails, and the final files are whole (before: 50-60 % FileNotFoundError)."""
    script = textwrap.dedent("""
        import sys, time
        import numpy as np, geopandas as gpd
        from affine import Affine
        from rasterio.crs import CRS
        from shapely.geometry import Point
        from farm_pipeline.core.geo import GeoRaster
        from farm_pipeline.io.raster import write_geotiff, write_geoparquet
        out, who, until = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
        rng = np.random.default_rng(who)
        r = GeoRaster(rng.integers(0, 255, (3, 256, 256), dtype=np.uint8), Affine(1, 0, 0, 0, -1, 256),
                      CRS.from_epsg(32615), band_names=("red", "green", "blue"), valid=np.ones((256, 256), bool))
        n = 20000
        g = gpd.GeoDataFrame({"v": np.full(n, who)}, geometry=[Point(i, i) for i in range(n)], crs=r.crs)
        while time.time() < until:  # start together
            time.sleep(0.005)
        fails = writes = 0
        t_end = until + 3.0
        while time.time() < t_end or writes < 20:
            for w in (lambda: write_geotiff(r, out + "/k.tif"), lambda: write_geoparquet(g, out + "/k.parquet")):
                writes += 1
                try:
                    w()
                except Exception as exc:
                    fails += 1
                    print(type(exc).__name__, exc, file=sys.stderr)
        print(writes, fails)
    """)
    start = time.time() + 4.0
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    procs = [subprocess.Popen([sys.executable, "-c", script, str(tmp_path), str(i), str(start)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=REPO)
             for i in (1, 2)]
    outs = [p.communicate(timeout=120) for p in procs]
    for p, (so, se) in zip(procs, outs):
        assert p.returncode == 0, se[-2000:]
        writes, fails = map(int, so.split())
        assert writes >= 20
        assert fails == 0, f"{fails} of {writes} concurrent writes failed: {se[-1500:]}"
    from farm_pipeline.io.raster import read_geoparquet, read_geotiff

    r = read_geotiff(tmp_path / "k.tif")
    assert r.data.shape == (3, 256, 256)
    g = read_geoparquet(tmp_path / "k.parquet")
    assert len(g) == 20000 and g.v.nunique() == 1  # one writer's whole file
    assert sorted(p.name for p in tmp_path.iterdir()) == ["k.parquet", "k.tif"]  # no temp left


# ------------------------------------------------------------------ permissions


def test_artifacts_follow_the_umask_through_the_io_manager(tmp_path, umask022):
    """tif, parquet, glb and json artifacts are 0644 under umask 022 (were 0600 from mkstemp)."""
    from dagster import materialize

    from resources.io import FarmArtifactIOManager
    from tests.dagster.test_io_manager import blob_c, points_b, raster_a, summary, table_d

    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    assert materialize([raster_a, points_b, blob_c, table_d], partition_key="reg__c000_r000",
                       resources={"io_manager": io}).success
    assert materialize([summary], resources={"io_manager": io}).success
    files = sorted(p for p in (tmp_path / "art").rglob("*") if p.is_file())
    assert {p.suffix for p in files} == {".tif", ".parquet", ".glb", ".json"}
    assert {str(p.relative_to(tmp_path)): oct(_mode(p)) for p in files} == \
        {str(p.relative_to(tmp_path)): "0o644" for p in files}
    os.umask(0o002)
    write_bytes_atomic(tmp_path / "g.bin", b"x")
    assert _mode(tmp_path / "g.bin") == 0o664


def test_library_writers_follow_the_umask(tmp_path, umask022):
    from farm_pipeline.core.memo import DiskMemo
    from farm_pipeline.scene.build import write_glb
    from farm_pipeline.synth.farm import write_synthetic_region

    write_glb(tmp_path / "t.glb", b"glTF")
    m = DiskMemo(tmp_path / "memo")
    m.put("abc", {"x": 1})
    assert m.get("abc") == {"x": 1}
    write_synthetic_region(tmp_path / "reg", name="perm", seed=1, size_m=128, pixel_size=2.0, tile_size_m=64, halo_m=8)
    files = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert len(files) > 5
    assert {oct(_mode(p)) for p in files} == {"0o644"}, {str(p): oct(_mode(p)) for p in files}


@pytest.mark.parametrize("mode", [0o644, 0o664, 0o600])
def test_save_edits_keeps_the_edits_file_mode(tmp_path, umask022, mode):
    from farm_pipeline.editing import Edits, load_edits, save_edits

    p = tmp_path / "edits.yaml"
    p.write_text("version: 1\n")
    os.chmod(p, mode)
    save_edits(Edits.model_validate({"region": {"tree_count": 5}}), p)
    assert _mode(p) == mode
    assert load_edits(p).region.tree_count == 5
    # a symlinked edits file stays a link, its target keeps its mode
    link = tmp_path / "link.yaml"
    link.symlink_to(p)
    save_edits(Edits.model_validate({"region": {"tree_count": 6}}), link)
    assert link.is_symlink() and _mode(p) == mode and load_edits(p).region.tree_count == 6
    new = tmp_path / "new.yaml"
    save_edits(Edits.model_validate({}), new)
    assert _mode(new) == 0o644


def test_edit_cli_keeps_the_edits_file_mode(tmp_path, umask022, monkeypatch):
    """The README's edit command on a 0664 edits file leaves it 0664 (was reset to 0600)."""
    from assets import edit_cli
    from farm_pipeline.synth.farm import write_synthetic_region

    write_synthetic_region(tmp_path, name="em", seed=2, size_m=128, pixel_size=2.0, tile_size_m=64, halo_m=8)
    ed = tmp_path / "edits.yaml"
    ed.write_text("version: 1\n")
    os.chmod(ed, 0o664)
    monkeypatch.setenv("DAGSTER_HOME", str(tmp_path / "dh"))
    rc = edit_cli.main([str(tmp_path / "region.yaml"), "--edits", str(ed), "--no-rebuild", "region", "--tree-count", "9"])
    assert rc == 0
    assert _mode(ed) == 0o664
    assert "tree_count: 9" in ed.read_text()


# ------------------------------------------------------------------ keys that become paths


def test_tile_key_regex_refuses_a_final_newline():
    from farm_pipeline.core.errors import InputError
    from farm_pipeline.core.tiles import KEY_RE, parse_tile_key

    assert KEY_RE.match("ed__c000_r000")
    assert not KEY_RE.match("ed__c000_r000\n")
    with pytest.raises(InputError):
        parse_tile_key("ed__c000_r000\n")


@pytest.mark.parametrize("key", ["ed__c000_r000\n", "../../secret__c000_r000", "ed__c000_r000/../../x"])
def test_io_manager_refuses_newline_and_traversal_keys(tmp_path, key):
    """Dynamic partition keys (as the UI's "Add partition" or a sensor adds them) are not checked by
    Dagster for a newline; the IO manager refuses them before they become a file name."""
    from dagster import DagsterInstance, DynamicPartitionsDefinition, asset, materialize

    from resources.io import FarmArtifactIOManager

    @asset(partitions_def=DynamicPartitionsDefinition(name="keys_probe"))
    def thing():
        return {"x": 1}

    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions("keys_probe", [key])
    root = tmp_path / "a" / "root"
    res = materialize([thing], partition_key=key, instance=inst,
                      resources={"io_manager": FarmArtifactIOManager(root=str(root))}, raise_on_error=False)
    assert not res.success
    msgs = " ".join(str(e.event_specific_data) for e in res.all_events if e.is_failure)
    assert "unsafe partition key" in msgs
    assert [p for p in tmp_path.rglob("*") if p.is_file()] == []


def test_fidelity_summary_never_reads_outside_the_root(tmp_path):
    """A `../` partition key (addable from the UI) must not pull a JSON from outside the root
    into the summary (before: by_region ['../../../secret'], psnr mean 99)."""
    from dagster import DagsterInstance, materialize

    from assets.evaluation import fidelity_summary
    from assets.partitions import TILES
    from resources.io import FarmArtifactIOManager

    root = tmp_path / "a" / "art"
    (root / "fidelity_metrics").mkdir(parents=True)
    (root / "fidelity_metrics" / "ok__c000_r000.json").write_text(json.dumps({"psnr": 20.0}))
    (tmp_path / "a" / "secret__c000_r000.json").write_text(json.dumps({"psnr": 99.0}))
    (root / "fidelity_metrics" / "ok__c000_r001\n.json").write_text(json.dumps({"psnr": 50.0}))
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions(TILES, ["ok__c000_r000", "../../secret__c000_r000", "ok__c000_r001\n"])
    res = materialize([fidelity_summary], instance=inst, resources={"io_manager": FarmArtifactIOManager(root=str(root))})
    assert res.success
    s = json.loads((root / "fidelity_summary" / "fidelity_summary.json").read_text())
    assert s["tiles"] == 1 and s["psnr"]["mean"] == 20.0
    assert list(s["by_region"]) == ["ok"]
    md = res.asset_materializations_for_node("fidelity_summary")[0].metadata
    assert md["invalid_partition_keys_skipped"].value == 2


# ------------------------------------------------------------------ a full DAGSTER_HOME


_FULL_HOME_DRIVER = """
import sqlite3, sys
import dagster, sqlalchemy.exc
import assets.registry
from assets import run_region

where, kind = sys.argv[1], sys.argv[2]

def boom(*a, **k):
    if kind == "sqlite":
        raise sqlalchemy.exc.OperationalError("INSERT INTO runs (run_body) VALUES (?)", ("x" * 10000,),
                                              sqlite3.OperationalError("disk I/O error"))
    raise OSError(28, "No space left on device")

if where == "instance":
    dagster.DagsterInstance.get = staticmethod(boom)
elif where == "registration":
    assets.registry.register_tiles = boom
else:
    dagster.JobDefinition.execute_in_process = boom
sys.exit(run_region.main(sys.argv[3:]))
"""


@pytest.mark.parametrize("where,kind", [("instance", "sqlite"), ("registration", "oserror"), ("run", "sqlite")])
def test_run_region_full_dagster_home_is_one_clear_line(tmp_path, where, kind):
    """A full DAGSTER_HOME (sqlite 'disk I/O error' or ENOSPC, when the instance is opened, at tile
    registration or while a tile runs) gives one line on stderr and rc 2, not a sqlalchemy trace."""
    from farm_pipeline.synth.farm import write_synthetic_region

    write_synthetic_region(tmp_path / "reg", name="full", seed=3, size_m=128, pixel_size=2.0, tile_size_m=64, halo_m=8)
    home = tmp_path / "dh"
    home.mkdir()
    env = {**os.environ, "PYTHONPATH": str(REPO), "DAGSTER_HOME": str(home),
           "FARM_ARTIFACT_ROOT": str(tmp_path / "art"), "FARM_MEMO": "0"}
    env.pop("FARM_REGIONS", None)
    r = subprocess.run([sys.executable, "-c", _FULL_HOME_DRIVER, where, kind,
                        str(tmp_path / "reg" / "region.yaml"), "--tiles", "full__c000_r000"],
                       cwd=REPO, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 2, r.stderr[-3000:]
    # (Dagster's own Beta/Preview warnings at import are not ours to silence)
    lines = [ln for ln in r.stderr.splitlines() if ln.startswith("error")]
    assert len(lines) == 1, r.stderr[-3000:]
    assert lines[0].startswith(f"error: Dagster instance at {home}: disk full / storage error: ")
    assert ("disk I/O error" if kind == "sqlite" else "No space left on device") in lines[0]
    assert "xxxxxxxx" not in r.stderr and "Traceback" not in r.stderr


def test_run_region_other_errors_still_raise(tmp_path, monkeypatch):
    import dagster

    from assets import run_region

    monkeypatch.setenv("DAGSTER_HOME", str(tmp_path))

    def boom(*a, **k):
        raise RuntimeError("a bug")

    monkeypatch.setattr(dagster.DagsterInstance, "get", staticmethod(boom))
    with pytest.raises(RuntimeError, match="a bug"):
        run_region.main([])

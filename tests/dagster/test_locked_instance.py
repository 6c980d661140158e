"""A run history locked by a second process (issue 18, "Bad input"): ``python -m assets.run_region``
stops with one line naming the locked database, no stack trace, and writes no artifact.

Slow (``pytest -m slow``): Dagster's sqlite storage waits out the lock (busy timeouts and its own
retries, ~45-60 s of mostly idle wall) before the command gives up.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

_HOLD = """
import sqlite3, sys, time
con = sqlite3.connect(sys.argv[1], isolation_level=None)
con.execute("BEGIN EXCLUSIVE")
print("locked", flush=True)
time.sleep(300)
"""


@pytest.mark.slow
def test_run_region_reports_a_locked_run_history_in_one_line(tmp_path):
    from dagster import DagsterInstance

    from farm_pipeline.synth.farm import write_synthetic_region

    write_synthetic_region(tmp_path / "r", name="lck", seed=2, size_m=128, pixel_size=1.0, tile_size_m=128, halo_m=8)
    home, art = tmp_path / "home", tmp_path / "art"
    home.mkdir()
    (home / "dagster.yaml").write_text("telemetry:\n  enabled: false\n")
    with DagsterInstance.from_config(str(home)) as inst:  # the instance's databases exist, as after any run
        inst.get_runs(limit=1)
        inst.get_dynamic_partitions("tiles")
    index = home / "history" / "runs" / "index.db"
    assert index.exists()
    holder = subprocess.Popen([sys.executable, "-c", _HOLD, str(index)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        env = {**os.environ, "PYTHONPATH": str(REPO), "DAGSTER_HOME": str(home), "FARM_ARTIFACT_ROOT": str(art)}
        r = subprocess.run([sys.executable, "-m", "assets.run_region", str(tmp_path / "r" / "region.yaml"),
                            "--workers", "1", "--no-region"], cwd=REPO, env=env, capture_output=True, text=True,
                           timeout=300)
    finally:
        holder.kill()
        holder.wait(timeout=10)
    assert r.returncode == 2, r.stdout[-2000:] + r.stderr[-2000:]
    assert "Traceback" not in r.stderr and "Traceback" not in r.stdout
    last = r.stderr.strip().splitlines()[-1]
    print("\n" + last)
    assert last.startswith(f"error: Dagster instance at {home}: the run history is locked by another process ("), last
    assert str(index) in last and "database is locked" in last
    assert not art.exists() or not [p for p in art.rglob("*") if p.is_file()]  # nothing half-written

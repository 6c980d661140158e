"""Crash safety and determinism of the whole tile pipeline (issue: reliability).

* SIGKILL a materialisation at the rename of a GeoTIFF, a GeoParquet and a glb: no partial or
  corrupt artifact ever appears under a final name, and a rerun gives the same bytes as an
  uninterrupted run.
* Two clean runs, and a run with the tiles in another order, give byte-identical artifacts.
"""

import hashlib
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def tiny_region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("tiny")
    write_synthetic_region(d, name="tiny", seed=11, size_m=192, pixel_size=1.0, tile_size_m=96, halo_m=12)
    return d / "region.yaml"


def _run(region, root, keys, kill_suffix=None, nth=1, env=None):
    import os

    cmd = [sys.executable, "-m", "tests.system.crash_runner", str(region), str(root), ",".join(keys)]
    if kill_suffix:
        cmd += ["--kill-suffix", kill_suffix, "--kill-nth", str(nth)]
    return subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=900,
                          env={**os.environ, **(env or {})})


def _hashes(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file() and not _hidden(root, p)}


def _hidden(root: Path, p: Path) -> bool:
    """A temp file, or a file inside a temp folder (a folder artifact being written)."""
    return any(part.startswith(".") for part in p.relative_to(root).parts)


def _check_whole(root: Path):
    """Every artifact under a final name is complete and readable."""
    from farm_pipeline.io.raster import read_geoparquet, read_geotiff

    for p in root.rglob("*"):
        if not p.is_file() or _hidden(root, p):
            continue
        if p.suffix == ".tif":
            read_geotiff(p)
        elif p.suffix == ".parquet":
            read_geoparquet(p)
        elif p.suffix == ".glb":
            b = p.read_bytes()
            assert b[:4] == b"glTF" and int.from_bytes(b[8:12], "little") == len(b), p
        elif p.suffix == ".json":
            import json

            json.loads(p.read_text())


KEYS = ["tiny__c000_r000", "tiny__c001_r000", "tiny__c000_r001", "tiny__c001_r001"]


@pytest.fixture(scope="module")
def clean_run(tiny_region, tmp_path_factory):
    root = tmp_path_factory.mktemp("clean")
    r = _run(tiny_region, root, KEYS)
    assert r.returncode == 0, r.stderr[-3000:]
    return _hashes(root)


def test_two_clean_runs_and_other_order_are_byte_identical(tiny_region, clean_run, tmp_path):
    again = tmp_path / "again"
    r = _run(tiny_region, again, list(reversed(KEYS)))
    assert r.returncode == 0, r.stderr[-3000:]
    h = _hashes(again)
    assert h.keys() == clean_run.keys()
    diff = [k for k in h if h[k] != clean_run[k]]
    assert not diff, f"artifacts differ between runs: {diff}"


def test_single_threaded_worker_gives_the_same_bytes(tiny_region, clean_run, tmp_path):
    """A worker with one math-library thread (as dask/celery workers often have) writes the
    same artifacts as a default-threaded one."""
    one = tmp_path / "one_thread"
    r = _run(tiny_region, one, KEYS[:2], env={"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
                                               "MKL_NUM_THREADS": "1"})
    assert r.returncode == 0, r.stderr[-3000:]
    h = _hashes(one)
    assert h and all(h[k] == clean_run[k] for k in h), [k for k in h if h[k] != clean_run[k]]


def _artifacts(hashes, suffix: str, key: str) -> set[str]:
    """The tile's artifacts of one format as they are committed: a file ``<asset>/<key><suffix>``,
    or a folder ``<asset>/<key>/`` of such files, swapped in whole (``tile_scene``'s contents)."""
    out = set()
    for k in hashes:
        parts = k.split("/")
        if k.endswith(suffix) and key in k:
            out.add("/".join(parts[:-1]) + "/" if len(parts) >= 3 and parts[-2] == key else k)
    return out


@pytest.mark.parametrize("suffix", [".tif", ".parquet", ".glb"])
def test_sigkill_mid_tile_then_rerun(tiny_region, clean_run, tmp_path, suffix):
    n_of_suffix = len(_artifacts(clean_run, suffix, KEYS[0]))
    if n_of_suffix == 0:
        pytest.skip(f"the pipeline writes no {suffix} artifact per tile yet")
    root = tmp_path / "crash"
    nth = max(1, (n_of_suffix + 1) // 2)  # somewhere in the middle of the tile
    r = _run(tiny_region, root, KEYS[:1], kill_suffix=suffix, nth=nth)
    assert r.returncode == -9, f"expected SIGKILL, got {r.returncode}: {r.stderr[-2000:]}"
    _check_whole(root)
    partial = _hashes(root)
    # the killed artifact never appeared: exactly the nth - 1 earlier ones of that format exist
    assert len(_artifacts(partial, suffix, KEYS[0])) == nth - 1
    hidden = [p for p in root.rglob(".*") if p.name.endswith(suffix) or suffix in p.name
              or (p.is_dir() and any(f.suffix == suffix for f in p.iterdir()))]
    assert hidden, "the killed write should have left only a hidden temp file or folder"
    # rerun the same tile, uninterrupted: it completes and equals the clean run
    r = _run(tiny_region, root, KEYS[:1])
    assert r.returncode == 0, r.stderr[-3000:]
    _check_whole(root)
    h = _hashes(root)
    want = {k: v for k, v in clean_run.items() if KEYS[0] in k or k.count("/") == 0}
    assert {k: h[k] for k in want if k in h} == want
    assert not list(root.rglob(".*")), "stale temp files or folders left behind"

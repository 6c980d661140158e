"""Materialise one tile in several fresh processes with different thread settings and compare
the sha256 of every artifact (issue 13: byte determinism on any machine).

    python scripts/check_determinism.py [--region REGION_YAML --tile KEY] [--workdir DIR] [--runs N]

Without ``--region`` a small synthetic region (96 m tiles at 1 m) is written to the work
folder and its first tile is used. Each run is a fresh interpreter that materialises every
asset of the tile's job and of its evaluation job through Dagster (``tests/system/crash_runner.py``
``--evaluate``) with its own thread
settings for OpenMP, MKL, OpenBLAS, OpenCV, torch and llvmpipe, its own ``PYTHONHASHSEED``
(so an iteration order of sets or str-keyed dicts that leaks into the bytes shows up too)
and its own empty cache folder (no strands memo or appearance curve shared between runs).
Prints one row per run and per differing artifact, then as its last line a JSON object with
``identical`` (bool), ``runs``, ``artifacts`` and ``differing`` (the artifacts whose bytes
differ). ``--dispatch`` emulates CPUs without AVX-512 / AVX2 instead (see docs/DETERMINISM.md).
Exit status 0 when every run wrote the same bytes, 1 otherwise.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

_THREAD_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS", "OPENCV_FOR_THREADS_NUM",
                "LP_NUM_THREADS", "NUMEXPR_NUM_THREADS")

#: (label, threads for every library or None for the library's default, PYTHONHASHSEED)
SETTINGS = [
    ("default", None, "0"),
    ("1 thread", 1, "1"),
    ("2 threads", 2, "2"),
    ("default", None, "random"),
    ("4 threads (oversubscribed)", 4, "3"),
    ("1 thread", 1, "4"),
]


#: Emulate a CPU without AVX-512 / AVX2 (``--dispatch``): every library's runtime dispatch is
#: told to stop at that instruction set, as it would on an older or different x86 CPU.
DISPATCH = {
    "avx2": {"ATEN_CPU_CAPABILITY": "avx2", "MKL_ENABLE_INSTRUCTIONS": "AVX2",
             "ONEDNN_MAX_CPU_ISA": "AVX2", "OPENCV_CPU_DISABLE": "AVX512_SKX,AVX512_COMMON",
             "NPY_DISABLE_CPU_FEATURES": "AVX512F AVX512CD AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL AVX512_SPR"},
    "sse4": {"ATEN_CPU_CAPABILITY": "default", "MKL_ENABLE_INSTRUCTIONS": "SSE4_2",
             "ONEDNN_MAX_CPU_ISA": "SSE41", "OPENCV_CPU_DISABLE": "AVX512_SKX,AVX512_COMMON,AVX2,FMA3,AVX,FP16",
             "NPY_DISABLE_CPU_FEATURES": "AVX512F AVX512CD AVX512_SKX AVX512_CLX AVX512_CNL AVX512_ICL AVX512_SPR "
                                         "AVX2 FMA3 F16C AVX"},
}


def _env(threads: int | None, hashseed: str, dispatch: str | None = None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in _THREAD_VARS + ("FARM_MEMO_DIR",)}
    env.update(DISPATCH.get(dispatch or "", {}))
    if threads is not None:
        env.update({k: str(threads) for k in _THREAD_VARS})
    env["PYTHONHASHSEED"] = hashseed
    env.setdefault("EGL_PLATFORM", "surfaceless")
    return env


def hashes(root: Path) -> dict[str, str]:
    """sha256 of every artifact file under ``root`` (hidden temporaries excluded)."""
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file() and not p.name.startswith(".")}


def small_region(workdir: Path) -> tuple[Path, str]:
    """A small synthetic region (192 m at 1 m, 96 m tiles, 12 m halo) and its first tile: fields,
    trees, roads and grass. On this tile cv2.magnitude's thread-dependent rounding changed
    ``region_labels`` between fresh processes (the defect of issue 13)."""
    from farm_pipeline.synth.farm import write_synthetic_region

    d = workdir / "region"
    if not (d / "region.yaml").exists():
        write_synthetic_region(d, name="tiny", seed=11, size_m=192, pixel_size=1.0, tile_size_m=96, halo_m=12)
    return d / "region.yaml", "tiny__c000_r000"


def run_all(region: Path, key: str, workdir: Path, runs: int = 5, parallel: int = 2,
            dispatch: bool = False) -> dict:
    """Materialise ``key`` in ``runs`` fresh processes (``parallel`` at a time); compare bytes.

    With ``dispatch`` the runs after the first emulate other CPUs (:data:`DISPATCH`) instead of
    other thread counts: a report of which artifacts are not bit-exact across CPUs."""
    settings = [SETTINGS[i % len(SETTINGS)] for i in range(runs)]
    if dispatch:
        settings = [("default", None, "0", None)] + [(f"as {d}", None, "0", d) for d in DISPATCH]
    settings = [s if len(s) == 4 else (*s, None) for s in settings]
    procs, results = [], []
    pending = list(enumerate(settings))
    t0 = time.time()
    while pending or procs:
        while pending and len(procs) < parallel:
            i, (label, threads, seed, disp) = pending.pop(0)
            root = workdir / f"run{i}"
            # --evaluate: the evaluation assets (off the production tile job) are covered too
            cmd = [sys.executable, "-m", "tests.system.crash_runner", str(region), str(root), key, "--evaluate"]
            # a cache folder of its own: a strands memo or appearance curve left by another run
            # would otherwise hide a difference
            env = {**_env(threads, seed, disp), "FARM_CACHE_DIR": str(workdir / f"cache{i}")}
            p = subprocess.Popen(cmd, cwd=REPO, env=env, stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True)
            procs.append((i, label, threads, seed, root, p, time.time()))
        for item in list(procs):
            i, label, threads, seed, root, p, ts = item
            if p.poll() is None:
                continue
            out, err = p.communicate()
            procs.remove(item)
            results.append({"run": i, "label": label, "threads": threads, "hashseed": seed, "rc": p.returncode,
                            "seconds": round(time.time() - ts, 1), "root": root, "stderr": err[-3000:]})
        time.sleep(0.2)
    results.sort(key=lambda r: r["run"])
    failed = [r for r in results if r["rc"] != 0]
    all_h = [hashes(r["root"]) if r["rc"] == 0 else {} for r in results]
    names = sorted(set().union(*all_h))
    differing = [n for n in names if len({h.get(n) for h in all_h}) > 1]
    print(f"{'run':>3} {'setting':<28} {'hashseed':>8} {'rc':>3} {'s':>6} {'artifacts':>9}")
    for r, h in zip(results, all_h):
        print(f"{r['run']:>3} {r['label']:<28} {r['hashseed']:>8} {r['rc']:>3} {r['seconds']:>6} {len(h):>9}")
    for n in differing:
        print(f"differs: {n}: " + " ".join((h.get(n) or "-")[:10] for h in all_h))
    for r in failed:
        print(f"run {r['run']} failed:\n{r['stderr']}", file=sys.stderr)
    summary = {"identical": not failed and not differing and bool(names), "runs": len(results),
               "artifacts": len(names), "names": names, "differing": differing, "failed_runs": [r["run"] for r in failed],
               "wall_seconds": round(time.time() - t0, 1)}
    return summary


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--region", type=Path)
    ap.add_argument("--tile")
    ap.add_argument("--workdir", type=Path)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--parallel", type=int, default=2)
    ap.add_argument("--dispatch", action="store_true",
                    help="emulate CPUs without AVX-512 / AVX2 instead of varying thread counts")
    a = ap.parse_args(argv)
    workdir = a.workdir or Path(tempfile.mkdtemp(prefix="farm-determinism-"))
    if a.region:
        if not a.tile:
            ap.error("--region needs --tile")
        region, key = a.region, a.tile
    else:
        region, key = small_region(workdir)
    summary = run_all(region, key, workdir, a.runs, a.parallel, a.dispatch)
    print(json.dumps(summary))
    return 0 if summary["identical"] else 1


if __name__ == "__main__":
    sys.path.insert(0, str(REPO))
    sys.exit(main())

"""Big regions with bounded memory (reliability issue, item 3).

Writes a synthetic GeoTIFF of SIZE x SIZE px (default 20,000² = 100 km² at 0.5 m) to disk in
strips (never holding it in memory), registers its tiles as Dagster partitions, then
materialises a sample of tiles through the tile job, each in its own process, measuring peak
RSS per worker.  Prints a table, then one JSON line with ``tiles``, ``register_seconds``,
``peak_rss_gb`` (and more).

    .venv/bin/python benchmarks/bigregion.py [--size 20000] [--sample 2] [--workdir /tmp/bigregion]
"""

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def write_big_tif(path: Path, size: int, pixel_size: float, seed: int = 0) -> float:
    """A farm-like mosaic written strip by strip (tiled, deflate)."""
    import rasterio
    from affine import Affine
    from rasterio.windows import Window

    if path.exists():
        return 0.0
    t0 = time.perf_counter()
    rs = np.random.default_rng(seed)
    palette = rs.integers(40, 200, size=(64, 3)).astype(np.uint8)
    block = 512
    tmp = path.with_suffix(".tmp.tif")
    with rasterio.open(tmp, "w", driver="GTiff", width=size, height=size, count=3, dtype="uint8",
                       crs="EPSG:32615", transform=Affine(pixel_size, 0, 400000, 0, -pixel_size, 4700000),
                       tiled=True, blockxsize=512, blockysize=512, compress="deflate", BIGTIFF="YES") as dst:
        cols = np.arange(size)
        for r0 in range(0, size, block):
            h = min(block, size - r0)
            rows = np.arange(r0, r0 + h)[:, None]
            field = ((rows // 700) * 131 + (cols[None, :] // 900) * 17) % 64       # parcels ~350-450 m
            stripes = (((rows + cols[None, :] * ((field % 3) - 1)) // 4) % 2) * 18  # row texture
            img = palette[field].astype(np.int16) + stripes[..., None].astype(np.int16)
            data = np.clip(img, 0, 255).astype(np.uint8)
            dst.write(np.moveaxis(data, -1, 0), window=Window(0, r0, size, h))
    os.replace(tmp, path)
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", type=int, default=20000)
    ap.add_argument("--pixel-size", type=float, default=0.5)
    ap.add_argument("--sample", type=int, default=2, help="tiles to materialise")
    ap.add_argument("--workdir", default="/tmp/farm-bigregion")
    a = ap.parse_args()
    wd = Path(a.workdir)
    wd.mkdir(parents=True, exist_ok=True)
    img = wd / f"big_{a.size}.tif"
    write_s = write_big_tif(img, a.size, a.pixel_size)
    cfg = wd / "big.yaml"
    cfg.write_text(f"name: big\nimagery: {img.name}\ntile_size_m: 512\nhalo_m: 32\nseed: 0\n")

    from dagster import DagsterInstance

    from assets.registry import register_tiles
    from resources import RegionCatalog

    t0 = time.perf_counter()
    inst = DagsterInstance.ephemeral()
    keys = register_tiles(inst, RegionCatalog(region_configs=[str(cfg)]))
    register_s = time.perf_counter() - t0
    rs = np.random.default_rng(0)
    sample = sorted(rs.choice(keys, size=min(a.sample, len(keys)), replace=False).tolist())
    rows = []
    peak = 0.0
    for k in sample:
        t1 = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "tests.crash_runner", str(cfg), str(wd / "artifacts"), k],
                           cwd=REPO, capture_output=True, text=True)
        dt = time.perf_counter() - t1
        ru = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024 ** 2  # GiB (ru_maxrss in KiB)
        peak = max(peak, ru)
        rows.append((k, r.returncode == 0, dt, ru))
        if r.returncode != 0:
            print(r.stderr[-2000:], file=sys.stderr)
    km2 = (a.size * a.pixel_size / 1000) ** 2
    print(f"{'region':<28}{a.size}² px at {a.pixel_size} m = {km2:.1f} km², {len(keys)} tiles")
    print(f"{'write GeoTIFF (s)':<28}{write_s:.1f}" + ("  (existing file reused)" if write_s == 0 else ""))
    print(f"{'register tiles (s)':<28}{register_s:.2f}")
    print(f"{'tile':<28}{'ok':<6}{'seconds':>9}{'peak RSS GB (max so far)':>28}")
    for k, ok, dt, ru in rows:
        print(f"{k:<28}{str(ok):<6}{dt:>9.1f}{ru:>28.2f}")
    print(json.dumps({"tiles": len(keys), "register_seconds": round(register_s, 3), "peak_rss_gb": round(peak, 3),
                      "km2": round(km2, 2), "sampled": len(sample), "sample_ok": all(r[1] for r in rows),
                      "seconds_per_tile": round(float(np.mean([r[2] for r in rows])), 2) if rows else None}))


if __name__ == "__main__":
    main()

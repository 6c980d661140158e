"""The tile grid is bounded: finite tile size, at least MIN_TILE_PX px per tile, at most max_tiles tiles."""

from __future__ import annotations

import os
import struct
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pytest

from farm_pipeline.core.errors import ConfigError
from farm_pipeline.core.tiles import DEFAULT_MAX_TILES, MIN_TILE_PX
from resources import RegionCatalog

from tests.conftest import write_region, write_tif

REPO = Path(__file__).resolve().parents[3]


def _huge_png(path: Path, w=60000, h=60000) -> Path:
    """A 70-odd-byte PNG whose header claims w x h px (the pixels are never decoded)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"\0\0\0\0"))
                     + chunk(b"IEND", b""))
    return path


def _run_region(cfg: Path, tmp_path: Path):
    env = {**os.environ, "DAGSTER_HOME": str(tmp_path / "dh"), "FARM_ARTIFACT_ROOT": str(tmp_path / "art"),
           "PYTHONPATH": str(REPO)}
    env.pop("FARM_MAX_TILES", None)
    return subprocess.run([sys.executable, "-m", "assets.run_region", str(cfg)], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=300)


def test_cli_infinite_tile_and_huge_png_give_one_line_errors(tmp_path):
    a = tmp_path / "inf"
    a.mkdir()
    write_tif(a / "image.tif", np.full((3, 64, 64), 90, np.uint8))
    r = _run_region(write_region(a, name="inf", tile_size_m=float("inf"), halo_m=4), tmp_path)
    assert r.returncode == 2, r.stderr[-3000:]
    assert "Traceback" not in r.stderr and "tile_size_m" in r.stderr and "finite" in r.stderr
    assert "inf.yaml" in r.stderr

    b = tmp_path / "huge"
    b.mkdir()
    _huge_png(b / "image.png")
    r = _run_region(write_region(b, name="huge", imagery="image.png", pixel_size=1.0, tile_size_m=128, halo_m=8),
                    tmp_path)
    assert r.returncode == 2, r.stderr[-3000:]
    err = [ln for ln in r.stderr.splitlines() if ln.startswith("error:")]
    assert len(err) == 1 and "Traceback" not in r.stderr, r.stderr[-3000:]
    assert "huge.yaml" in err[0] and "image.png" in err[0] and "219,961 tiles" in err[0]
    assert "max_tiles" in err[0] and "FARM_MAX_TILES" in err[0]
    assert not (tmp_path / "art").exists()


def test_huge_png_tile_count_limit_is_configurable(tmp_path, monkeypatch):
    monkeypatch.delenv("FARM_MAX_TILES", raising=False)
    _huge_png(tmp_path / "image.png")
    cfg = write_region(tmp_path, name="huge", imagery="image.png", pixel_size=1.0, tile_size_m=128, halo_m=8)
    with pytest.raises(ConfigError, match=f"more than max_tiles = {DEFAULT_MAX_TILES:,}"):
        RegionCatalog(region_configs=[str(cfg)]).tile_keys()
    monkeypatch.setenv("FARM_MAX_TILES", "300000")
    assert len(RegionCatalog(region_configs=[str(cfg)]).tile_keys()) == 469 * 469
    # the region config wins over the environment
    cfg = write_region(tmp_path, name="huge", imagery="image.png", pixel_size=1.0, tile_size_m=128, halo_m=8,
                       max_tiles=1000)
    with pytest.raises(ConfigError, match="more than max_tiles = 1,000"):
        RegionCatalog(region_configs=[str(cfg)]).tile_keys()


def test_sub_pixel_tile_on_a_geotiff_is_refused(tmp_path):
    write_tif(tmp_path / "image.tif", np.full((3, 256, 256), 90, np.uint8))  # 1 m pixels from the file
    cfg = write_region(tmp_path, name="tiny", tile_size_m=0.001, halo_m=0)
    cat = RegionCatalog(region_configs=[str(cfg)])
    with pytest.raises(ConfigError) as ei:
        cat.tile_keys()
    msg = str(ei.value)
    assert "tiny.yaml" in msg and "image.tif" in msg and f"at least {MIN_TILE_PX} px" in msg
    with pytest.raises(ConfigError, match=f"at least {MIN_TILE_PX} px"):
        cat.tile("tiny__c000_r000")
    # a tile of exactly MIN_TILE_PX px is fine
    cfg = write_region(tmp_path, name="tiny", tile_size_m=float(MIN_TILE_PX), halo_m=0)
    assert len(RegionCatalog(region_configs=[str(cfg)]).tile_keys()) == (256 // MIN_TILE_PX) ** 2


def test_config_pixel_size_tile_needs_min_px(tmp_path):
    from farm_pipeline.core.config import load_region

    write_tif(tmp_path / "image.tif", np.full((3, 64, 64), 90, np.uint8))
    with pytest.raises(ConfigError, match=f"at least {MIN_TILE_PX} pixels"):
        load_region(write_region(tmp_path, name="t", tile_size_m=8, halo_m=0, pixel_size=1.0))
    with pytest.raises(ConfigError, match="tile_size_m"):
        load_region(write_region(tmp_path, name="t", tile_size_m=float("inf"), halo_m=0))

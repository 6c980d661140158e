"""Shared fixtures: tiny seeded rasters with a real CRS, made in code (nothing downloaded)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
import rasterio
from affine import Affine

os.environ.setdefault("EGL_PLATFORM", "surfaceless")
# measured plant appearance curves (fields.appearance) are cached here, not in the user's home
os.environ.setdefault("FARM_CACHE_DIR", str(Path(__import__("tempfile").mkdtemp(prefix="farm-cache-"))))

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = REPO.parent / "shared" / "data"


def shared_data(*parts: str) -> Path:
    """Path under ../shared/data, or skip the test when it is absent (a user's clone)."""
    p = SHARED_DATA.joinpath(*parts)
    if not p.exists():
        pytest.skip(f"shared data not available: {p}")
    return p


def write_tif(path, data, transform=None, crs="EPSG:32615", nodata=None, descriptions=None):
    """Write an array (bands, H, W) as a GeoTIFF; transform defaults to 1 m pixels at UTM 500000/4600000."""
    data = np.asarray(data)
    if data.ndim == 2:
        data = data[None]
    if transform is None:
        transform = Affine(1.0, 0, 500000.0, 0, -1.0, 4600000.0)
    with rasterio.open(path, "w", driver="GTiff", width=data.shape[2], height=data.shape[1], count=data.shape[0],
                       dtype=data.dtype.name, crs=crs, transform=transform, nodata=nodata) as dst:
        dst.write(data)
        if descriptions:
            for i, d in enumerate(descriptions):
                dst.set_band_description(i + 1, d)
    return Path(path)


def random_rgb(h, w, bands=3, seed=0):
    rs = np.random.default_rng(seed)
    base = rs.integers(20, 230, size=(bands, 1, 1))
    noise = rs.integers(-20, 20, size=(bands, h, w))
    return np.clip(base + noise, 1, 255).astype(np.uint8)


def write_region(dirpath: Path, name="test_region", imagery="image.tif", **extra) -> Path:
    import yaml

    cfg = {"name": name, "imagery": imagery, **extra}
    p = Path(dirpath) / f"{name}.yaml"
    p.write_text(yaml.safe_dump(cfg))
    return p


def tiny_edit_region(d: Path, seed: int, name: str = "tiny") -> Path:
    """A one-tile synthetic region (128 m at 1 m, 12 m halo) with an empty edits file; its config path."""
    import yaml

    from farm_pipeline.synth.farm import write_synthetic_region

    write_synthetic_region(d, name=name, seed=seed, size_m=128, pixel_size=1.0, tile_size_m=128, halo_m=12)
    cfg_path = Path(d) / "region.yaml"
    cfg = yaml.safe_load(cfg_path.read_text())
    cfg["edits"] = "edits.yaml"
    cfg_path.write_text(yaml.safe_dump(cfg))
    (Path(d) / "edits.yaml").write_text("version: 1\n")
    return cfg_path


@pytest.fixture
def small_region(tmp_path):
    """A 300 x 200 px, 1 m, 4-band (RGB+NIR) GeoTIFF region with 128 m tiles and 16 m halo."""
    write_tif(tmp_path / "image.tif", random_rgb(200, 300, bands=4), descriptions=["red", "green", "blue", "nir"])
    return write_region(tmp_path, tile_size_m=128, halo_m=16)


_LAYER_MARKERS = {"unit": "unit", "dagster": "dagster", "system": "system"}


def pytest_collection_modifyitems(config, items):
    """Mark each test by the folder it lives in (tests/unit, tests/dagster, tests/system), so
    ``-m unit`` runs the fast library tests alone and ``-m 'not system'`` skips the
    multi-process / browser / database checks."""
    root = Path(__file__).resolve().parent
    for item in items:
        try:
            layer = Path(str(item.fspath)).resolve().relative_to(root).parts[0]
        except ValueError:
            continue
        if layer in _LAYER_MARKERS:
            item.add_marker(getattr(pytest.mark, _LAYER_MARKERS[layer]))

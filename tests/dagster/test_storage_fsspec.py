"""Artifacts through fsspec URIs other than a plain path, with the real ingestion assets.

``file://`` URIs take the IO manager's local branch (atomic local writes); a chained
``simplecache::file://`` URL is a different fsspec filesystem (SimpleCacheFileSystem over the
local one), so it takes the object-storage branch: write to a local temp file, upload under a
temporary name, move into place, and download again to read.  Both must give the same bytes as
a plain-path root, leave no temporary files, and feed a downstream asset.
"""

import hashlib
from pathlib import Path

import pytest
from dagster import AssetIn, DagsterInstance, asset, materialize

from assets.ingest import elevation_tile, imagery_tile
from assets.partitions import TILES, tiles_partitions
from farm_pipeline.core.geo import GeoRaster
from resources import FarmArtifactIOManager, RegionCatalog


@asset(partitions_def=tiles_partitions, ins={"imagery_tile": AssetIn()})
def imagery_summary(imagery_tile: GeoRaster) -> dict:
    """A downstream asset: proves the artifact is read back as a GeoRaster through the same URI."""
    return {"shape": list(imagery_tile.data.shape), "epsg": imagery_tile.crs.to_epsg(),
            "mean_red": round(float(imagery_tile.data[0][imagery_tile.valid].mean()), 6)}


@pytest.fixture(scope="module")
def region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("fsspec_region")
    write_synthetic_region(d, name="fs_synth", seed=2, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    return d / "region.yaml"


def _run(region, root: str, key: str):
    catalog = RegionCatalog(region_configs=[str(region)])
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, catalog.tile_keys())
    res = materialize([imagery_tile, elevation_tile, imagery_summary], partition_key=key, instance=instance,
                      resources={"regions": catalog, "io_manager": FarmArtifactIOManager(root=root)})
    assert res.success
    return res


def _digests(folder: Path) -> dict[str, str]:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("scheme", ["file", "simplecache::file"])
def test_fsspec_root_matches_plain_path(region, tmp_path, scheme):
    key = "fs_synth__c001_r001"
    plain = tmp_path / "plain"
    _run(region, str(plain), key)
    target = tmp_path / "via_uri"
    uri = f"{scheme}://{target}"
    res = _run(region, uri, key)
    # the files landed under the local folder the URI names, with the same names and bytes
    got, want = _digests(target), _digests(plain)
    assert sorted(got) == ["elevation_tile/fs_synth__c001_r001.tif", "imagery_summary/fs_synth__c001_r001.json",
                           "imagery_tile/fs_synth__c001_r001.tif"]
    assert got == want
    # no temporary upload or rename leftovers
    assert not [p for p in target.rglob("*") if p.name.startswith(".") or p.suffix == ".tmp"]
    # the recorded path is the URI's, and the downstream asset read the raster back through it
    md = res.asset_materializations_for_node("imagery_tile")[0].metadata
    assert md["path"].value.endswith("imagery_tile/fs_synth__c001_r001.tif")
    if scheme != "file":
        assert md["path"].value.startswith("simplecache::file://")
    import json

    summary = json.loads((target / "imagery_summary" / f"{key}.json").read_text())
    assert summary["shape"] == [4, 144, 144] and summary["epsg"] == 32615 and 0 < summary["mean_red"] < 255


def test_simplecache_write_is_not_the_local_branch(tmp_path):
    """The chained URL really goes through fsspec's put/mv path, not the local fast path."""
    from upath import UPath

    from resources.io import _is_local

    assert _is_local(UPath(f"file://{tmp_path}")) and _is_local(UPath(str(tmp_path)))
    assert not _is_local(UPath(f"simplecache::file://{tmp_path}"))

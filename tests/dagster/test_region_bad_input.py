"""Bad input at the region level (issue 16): two regions whose tiles overlap are processed
separately, never merged; the overlap is named in the region manifests, nothing crashes."""

import json

from dagster import DagsterInstance, materialize

from assets import region as region_assets
from assets.partitions import TILES
from farm_pipeline.synth.farm import write_synthetic_region
from resources import FarmArtifactIOManager, RegionCatalog


def test_two_overlapping_regions_are_stitched_separately_and_named(tmp_path):
    for name, seed in (("ova", 1), ("ovb", 2)):  # the same extent and CRS: every tile overlaps
        write_synthetic_region(tmp_path / name, name=name, seed=seed, size_m=128, pixel_size=1.0, tile_size_m=64,
                               halo_m=8)
    write_synthetic_region(tmp_path / "far", name="far", seed=3, size_m=128, pixel_size=1.0, tile_size_m=64,
                           halo_m=8, origin=(700000.0, 4600000.0))
    catalog = RegionCatalog(region_configs=[str(tmp_path / n / "region.yaml") for n in ("ova", "ovb", "far")])
    assert region_assets.region_overlaps(catalog) == {"ova": ["ovb"], "ovb": ["ova"]}
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, catalog.tile_keys())
    art = tmp_path / "art"
    res = materialize([region_assets.region_road_graph], instance=instance,
                      resources={"regions": catalog, "io_manager": FarmArtifactIOManager(root=str(art))})
    assert res.success  # no tile materialised yet: every tile missing, each region its own empty graph
    man = json.loads((art / "region_road_graph" / "region_road_graph.json").read_text())
    assert man["ova"]["overlaps_regions"] == ["ovb"] and man["far"]["overlaps_regions"] == []
    assert man["ova"]["tiles_missing"] == len([k for k in catalog.tile_keys() if k.startswith("ova__")])

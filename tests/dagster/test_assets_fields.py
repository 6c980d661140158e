"""materialize() of the field PLM assets (paper sec. 5) on one tile of a synthetic region."""

import numpy as np
import pytest
from dagster import DagsterInstance, materialize

from assets.fields import crop_instances, field_subcategories, orientation_map, strands, tile_fields, vitality_map
from assets.ingest import elevation_tile, imagery_tile
from assets.partitions import TILES
from assets.segmentation import field_polygons, layer_masks, region_labels, region_masks
from farm_pipeline.core.croptable import load_crop_table
from farm_pipeline.io.raster import read_geoparquet, read_geotiff
from resources import FarmArtifactIOManager, RegionCatalog
from resources.models import ModelWeights


@pytest.fixture(scope="module")
def synth_region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("synth_fields")
    write_synthetic_region(d, name="synth_f", seed=3, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    return d / "region.yaml"


@pytest.mark.slow
def test_materialize_field_assets(synth_region, tmp_path):
    catalog = RegionCatalog(region_configs=[str(synth_region)])
    keys = catalog.tile_keys()
    key = keys[0]
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, keys)
    art = tmp_path / "art"
    res = materialize(
        [imagery_tile, elevation_tile, region_masks, region_labels, layer_masks, field_polygons,
         field_subcategories, tile_fields, orientation_map, strands, vitality_map, crop_instances],
        partition_key=key, instance=instance,
        resources={"regions": catalog, "io_manager": FarmArtifactIOManager(root=str(art)), "models": ModelWeights()},
    )
    assert res.success
    for node in ("orientation_map", "strands", "vitality_map"):
        md = res.asset_materializations_for_node(node)[0].metadata
        assert "data:image/jpeg;base64" in md["preview"].value, node

    lay = read_geotiff(art / "layer_masks" / f"{key}.tif")
    om = read_geotiff(art / "orientation_map" / f"{key}.tif")
    assert om.band_names == ("angle", "confidence") and om.transform == lay.transform
    a, c = om.band("angle"), om.band("confidence")
    assert (a >= 0).all() and (a < np.pi).all() and (c >= 0).all() and (c <= 1).all()

    subs = read_geoparquet(art / "field_subcategories" / f"{key}.parquet")
    assert {"field_id", "subcategory", "similarity", "in_core"} <= set(subs.columns)
    assert any(col.startswith("sim_") for col in subs.columns) and subs["in_core"].any()

    # no region_fields materialised: the cut is the tile's own table (no crossing field), tile-local ids
    cut = read_geoparquet(art / "tile_fields" / f"{key}.parquet")
    assert list(cut["crop"]) == list(subs["crop"]) and not cut["crossing"].any()
    assert list(cut["region_field_id"] & 0xFFFFFFFF) == list(subs["field_id"])

    st = read_geoparquet(art / "strands" / f"{key}.parquet")
    assert st.crs.to_epsg() == 32615 and set(st["kind"]) <= {"sparse", "deformed", "dense"}
    assert (st["kind"] == "dense").sum() > 5
    x0, y0, x1, y1 = catalog.tile(key)[1].core_bounds
    b = st.total_bounds
    assert b[0] >= x0 - 1e-6 and b[2] <= x1 + 1e-6 and b[1] >= y0 - 1e-6 and b[3] <= y1 + 1e-6

    vm = read_geotiff(art / "vitality_map" / f"{key}.tif")
    vit = vm.band("vitality")
    fin = np.isfinite(vit)
    assert fin.any() and (vit[fin] >= 0).all() and (vit[fin] <= 1).all()
    ripe = vm.band("ripe")  # issue 21: 1 where the fit draws ripe plants, 0 on the other fields with vitality
    assert np.isin(ripe[fin], (0.0, 1.0)).all() and np.isnan(ripe[~fin]).all()

    plants = read_geoparquet(art / "crop_instances" / f"{key}.parquet")
    assert len(plants) > 1000
    assert {"crop", "stage", "vitality", "yaw", "scale", "height_m", "z"} <= set(plants.columns)
    core = catalog.tile(key)[1]
    assert core.core_contains(plants.geometry.x, plants.geometry.y).all()
    table = load_crop_table()
    ripe_stages = {table[c].ripe_stage for c in set(plants["crop"]) if table[c].ripe_stage is not None}
    if (ripe[fin] == 1).any():
        assert set(plants["stage"]) & ripe_stages  # ripe fields are drawn at their crop's ripe stage


def test_layer_params_from_region_config_and_run_config():
    from assets.fields import FieldLayoutConfig, _params
    from farm_pipeline.core.config import region_from_dict
    from farm_pipeline.core.errors import ConfigError

    cfg = region_from_dict({"name": "r", "imagery": "x.tif",
                            "params": {"fields": {"boundary_range_m": 9.0, "strands": {"epsilon": 0.3}}}})
    p = _params(cfg, FieldLayoutConfig())
    assert p.boundary_range_m == 9.0 and p.strands.epsilon == 0.3
    assert p.deform.omega1 == 10 and p.deform.omega2 == 50 and p.strands.lam == pytest.approx(np.pi / 16)
    p = _params(cfg, FieldLayoutConfig(epsilon=0.5, omega2=20.0))
    assert p.strands.epsilon == 0.5 and p.deform.omega2 == 20.0 and p.boundary_range_m == 9.0
    with pytest.raises(ConfigError, match="params.fields.bogus"):  # refused when the region is loaded
        region_from_dict({"name": "r", "imagery": "x.tif", "params": {"fields": {"bogus": 1}}})

"""Table 2 measures the product: the benchmark's rows are the Dagster tile assets (issue 15).

On one small synthetic tile: the benchmark's Ours artifacts are byte-identical to a plain
``materialize`` of the tile assets; a baseline row shares every upstream artifact with Ours and
differs only downstream of the assets its run config changes; a row's vitality method is the
one it runs, and without a GL context the calibrated vitality fails the run instead of
switching to Decolorize.
"""

import importlib.util
from pathlib import Path

import pytest
from dagster import AssetSelection, DagsterInstance, materialize

REPO = Path(__file__).resolve().parents[2]


def _bench():
    spec = importlib.util.spec_from_file_location("fidelity_bench_dagster", REPO / "benchmarks" / "fidelity.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def synth_region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("synth_table2")
    write_synthetic_region(d, name="synth_t2", seed=3, size_m=128, pixel_size=1.0, tile_size_m=128, halo_m=16)
    return d / "region.yaml"


@pytest.fixture(scope="module")
def bench_run(synth_region, tmp_path_factory):
    bench = _bench()
    work = tmp_path_factory.mktemp("table2_work")
    pipe = bench.TilePipeline(synth_region, work)
    key = pipe.keys[0]
    tile = pipe.catalog.tile(key)[1]
    out = bench.run_tile(pipe, key, tile, ["baseline", "ours_paper", "ours"], keep_artifacts=True)
    return bench, pipe, key, out


TILE_OUTPUTS = ("layer_masks", "field_subcategories", "strands", "vitality_map", "crop_instances", "tree_points",
                "road_edges", "grass_layer", "terrain_mesh", "tile_scene", "topdown_render")


def _file(root: Path, asset: str, key: str) -> Path:
    if (root / asset / key / "index.json").is_file():  # tile_scene: stored as its contents
        return root / asset / key / "index.json"
    (p,) = list((root / asset).glob(f"{key}.*"))
    return p


def test_benchmark_ours_artifacts_are_the_dagster_assets_bytes(bench_run, synth_region, tmp_path):
    from assets.definitions import ASSETS, RESOURCES, TILE_ASSET_KEYS
    from assets.partitions import TILES
    from resources import FarmArtifactIOManager, RegionCatalog

    bench, pipe, key, out = bench_run
    catalog = RegionCatalog(region_configs=[str(synth_region)])
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, catalog.tile_keys())
    art = tmp_path / "plain"
    sel = AssetSelection.assets(*TILE_ASSET_KEYS) - AssetSelection.groups("evaluation")
    res = materialize(ASSETS, selection=sel, partition_key=key, instance=instance,
                      resources={**RESOURCES, "regions": catalog, "io_manager": FarmArtifactIOManager(root=str(art))})
    assert res.success
    ours = pipe.root("ours", key)
    for asset in TILE_OUTPUTS:
        assert _file(ours, asset, key).read_bytes() == _file(art, asset, key).read_bytes(), asset
    # and the benchmark measured that render
    assert out["ours"]["psnr"] > 10 and out["ours"]["instances"] > 1000


def test_rows_share_upstream_and_differ_where_configured(bench_run):
    bench, pipe, key, out = bench_run
    ours, base, paper = pipe.root("ours", key), pipe.root("baseline", key), pipe.root("ours_paper", key)
    for asset in ("layer_masks", "field_subcategories", "strands", "vitality_map", "road_edges", "grass_layer",
                  "terrain_mesh"):
        assert _file(base, asset, key).read_bytes() == _file(ours, asset, key).read_bytes(), asset
    for asset in ("crop_instances", "tree_points", "tile_scene", "topdown_render"):
        assert _file(base, asset, key).read_bytes() != _file(ours, asset, key).read_bytes(), asset
    # the paper's row: another vitality map, the same strands and trees
    assert _file(paper, "vitality_map", key).read_bytes() != _file(ours, "vitality_map", key).read_bytes()
    for asset in ("strands", "tree_points"):
        assert _file(paper, asset, key).read_bytes() == _file(ours, asset, key).read_bytes(), asset
    assert out["baseline"]["psnr"] != out["ours"]["psnr"]


def test_field_texture_is_reported_per_crop_class_in_the_last_json(bench_run):
    """Issue 21: field_texture_ratio and field_ms_ssim per crop class, pooled per scene."""
    bench, pipe, key, out = bench_run
    tex = out["ours"]["field_texture"]
    assert tex and all(d["fields"] >= 1 and d["pixels"] > 0 for d in tex.values())
    assert all(d["field_texture_ratio"] is not None and 0 <= d["field_texture_ratio"] < 10 for d in tex.values())
    per_scene = {"s": bench.aggregate([out], ["ours", "baseline"])}
    agg = bench.scene_weighted(per_scene, ["ours", "baseline"])
    js = bench.table_json(agg, per_scene, {"s": 1}, False)
    assert set(js["field_texture_ratio"]["ours"]) == set(tex)
    c = next(iter(tex))
    assert js["field_texture_ratio"]["ours"][c] == tex[c]["field_texture_ratio"]
    assert js["per_scene"]["s"]["field_ms_ssim"]["ours"][c] == tex[c]["field_ms_ssim"]


def test_without_gl_the_benchmark_fails_instead_of_switching_method(synth_region, tmp_path, monkeypatch):
    import farm_pipeline.fields.appearance as ap

    def no_gl(*a, **k):
        raise ap.RenderUnavailable("cannot measure the plant appearance: no headless GL context (libEGL missing)")

    monkeypatch.setattr(ap, "_measure_isolated", no_gl)
    monkeypatch.setattr(ap, "_measure_many_isolated", no_gl)
    monkeypatch.setattr(ap, "_MEM", {})
    monkeypatch.setenv("FARM_CACHE_DIR", str(tmp_path / "cache"))
    bench = _bench()
    pipe = bench.TilePipeline(synth_region, tmp_path / "work")
    with pytest.raises(Exception, match="headless GL context"):
        pipe.run_ours(pipe.keys[0])

"""One parameter idiom, typed region ``params:``, Config classes generated from the parameter
models, and code versions derived from the source (issue 20, points 3 and 4)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from farm_pipeline.segmentation import layers
from farm_pipeline.environment import roads
from farm_pipeline.segmentation import proposals as segment
from farm_pipeline.environment import trees
from farm_pipeline.core.config import load_region, region_from_dict
from farm_pipeline.core.errors import ConfigError
from farm_pipeline.core.params import StageParams
from farm_pipeline.core.versioning import code_version

ROOT = Path(__file__).resolve().parents[3]


# ----------------------------------------------------------------------------- region params


def _region_yaml(tmp_path, params) -> Path:
    p = tmp_path / "region.yaml"
    p.write_text(yaml.safe_dump({"name": "r", "imagery": "x.tif", "params": params}))
    return p


def test_unknown_section_refused_naming_file_and_key(tmp_path):
    p = _region_yaml(tmp_path, {"treez": {}})
    with pytest.raises(ConfigError) as e:
        load_region(p)
    assert str(p) in str(e.value) and "params.treez" in str(e.value) and "unknown key" in str(e.value)


def test_misspelt_key_refused_naming_file_and_key(tmp_path):
    p = _region_yaml(tmp_path, {"trees": {"spacnig_m": 3}})
    with pytest.raises(ConfigError) as e:
        load_region(p)
    msg = str(e.value)
    assert str(p) in msg and "params.trees" in msg and "spacnig_m" in msg and "unknown key" in msg


@pytest.mark.parametrize("params, key", [
    ({"trees": {"k": 0}}, "k"),
    ({"roads": {"hint_polarity": "dark"}}, "hint_polarity"),
    ({"grass": {"soil_colour": [300, 0, 0]}}, "soil_colour"),
    ({"layers": {"min_field_m2": -1}}, "min_field_m2"),
    ({"segmentation": {"superpixel_m": 0}}, "superpixel_m"),
    ({"render": {"supersample": 9}}, "supersample"),
    ({"fields": {"strands": {"bogus": 1}}}, "bogus"),
])
def test_impossible_values_refused_at_load(params, key):
    with pytest.raises(ConfigError, match=key):
        region_from_dict({"name": "r", "imagery": "x.tif", "params": params}, source="r.yaml")


def test_every_stage_section_is_typed():
    cfg = region_from_dict({"name": "r", "imagery": "x.tif", "params": {
        "segmentation": {"superpixel_m": 6}, "layers": {"linear_max_width_m": 20},
        "trees": {"crown_radius_m": 2.5, "weights": [0, 1, 1, 0]}, "roads": {"ray_length_m": 60},
        "grass": {"projection_intensity": 0.4}, "terrain": {"max_error_m": 0.1}, "scene": {"texture_max_px": 512},
        "render": {"supersample": 3}, "evaluation": {"row_tolerance_deg": 15}}})
    p = cfg.params
    assert isinstance(p, StageParams)
    assert p.segmentation == segment.SegmentParams(superpixel_m=6)
    assert p.layers.linear_max_width_m == 20 and p.trees.weights == (0, 1, 1, 0)
    assert p.roads.ray_length_m == 60 and p.grass.projection_intensity == 0.4
    assert p.terrain.max_error_m == 0.1 and p.scene.texture_max_px == 512 and p.render.supersample == 3
    assert p.evaluation.row_tolerance_deg == 15
    assert region_from_dict({"name": "r", "imagery": "x.tif"}).params == StageParams()


def test_parameter_models_share_one_idiom():
    from farm_pipeline.core.params_base import ParamsModel

    for cls in (segment.SegmentParams, layers.LayerParams, trees.TreeParams, roads.RoadParams):
        assert issubclass(cls, ParamsModel)
        with pytest.raises(ConfigError, match="unknown key"):
            cls(no_such_knob=1)
        with pytest.raises(Exception):  # frozen
            cls().__setattr__(next(iter(cls.model_fields)), 1)


# ----------------------------------------------------------------------------- run config from the models


def test_run_config_classes_are_generated_from_the_parameter_models():
    from assets.environment import GrassConfig, RoadConfig, TreeConfig
    from assets.evaluation import FidelityConfig
    from assets.fields import FieldLayoutConfig
    from assets.scene import RenderConfig, SceneConfig, TerrainConfig, TilesetConfig
    from assets.segmentation import LayerConfig, RegionMaskConfig
    from farm_pipeline.core import params
    from farm_pipeline.fields.layout import FieldPLMParams

    pairs = [(RegionMaskConfig, segment.SegmentParams()), (LayerConfig, layers.LayerParams()),
             (TreeConfig, trees.TreeParams()), (RoadConfig, roads.RoadParams()),
             (GrassConfig, __import__("importlib").import_module("farm_pipeline.environment.ground").GrassParams()),
             (TerrainConfig, params.TerrainParams()), (SceneConfig, params.SceneParams()),
             (RenderConfig, params.RenderParams()), (TilesetConfig, params.TilesetParams()),
             (FidelityConfig, params.FidelityParams())]
    for cfg_cls, model in pairs:
        c = cfg_cls()
        shared = [f for f in cfg_cls.model_fields if f in type(model).model_fields]
        assert shared, cfg_cls
        for f in shared:
            assert getattr(c, f) == getattr(model, f), (cfg_cls.__name__, f)
            assert cfg_cls.model_fields[f].description == type(model).model_fields[f].description
    f, d = FieldLayoutConfig(), FieldPLMParams()
    assert (f.lam, f.epsilon, f.omega2, f.iterations, f.seed_spacing_m) == (
        d.strands.lam, d.strands.epsilon, d.deform.omega2, d.deform.iterations, d.seed_spacing_m)


def test_stage_params_priority_region_then_run_config():
    from assets.common import stage_params
    from assets.environment import TreeConfig

    cfg = region_from_dict({"name": "r", "imagery": "x.tif", "params": {"trees": {"crown_radius_m": 2.0, "k": 3}}})
    p = stage_params(cfg.params.trees, TreeConfig())
    assert p.crown_radius_m == 2.0 and p.k == 3 and p.box_scale == trees.TreeParams().box_scale
    p = stage_params(cfg.params.trees, TreeConfig(box_scale=1.0, k=3))
    assert p.box_scale == 1.0 and p.crown_radius_m == 2.0
    with pytest.raises(ConfigError, match="box_scale"):
        stage_params(cfg.params.trees, TreeConfig(box_scale=9.0))


# ----------------------------------------------------------------------------- region params reach the assets


def _tile_inputs(region_yaml: Path):
    import rasterio
    from rasterio.windows import from_bounds
    from scipy import ndimage as ndi

    from farm_pipeline.core.geo import GeoRaster
    from farm_pipeline.io.raster import read_tile_elevation, read_tile_imagery
    from resources import RegionCatalog

    cat = RegionCatalog(region_configs=[str(region_yaml)])
    best = None
    for key in cat.tile_keys():
        cfg, tile = cat.tile(key)
        img = read_tile_imagery(cfg, tile)
        with rasterio.open(region_yaml.parent / "truth" / "class_map.tif") as src:
            w = from_bounds(*img.bounds, src.transform).round_offsets().round_lengths()
            cls = src.read(1, window=w)
        n = int((cls == 2).sum())
        if best is None or n > best[0]:
            best = (n, key, cfg, tile, img, cls)
    _, key, cfg, tile, img, cls = best
    dem = read_tile_elevation(cfg, tile, img.crs)
    tree_ids, _ = ndi.label(cls == 2)
    field_ids, _ = ndi.label(cls == 1)
    lm = GeoRaster(np.stack([np.where(cls == 3, 0, cls).astype(np.int32), field_ids.astype(np.int32),
                             tree_ids.astype(np.int32)]), img.transform, img.crs, nodata=None,
                   band_names=("class", "field_id", "tree_region_id"), valid=img.valid)
    return cat, key, tile, img, dem, lm


@pytest.fixture(scope="module")
def synth_dir(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("synth_params")
    write_synthetic_region(d, name="synth_p", seed=5, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    return d


def _with_params(synth_dir: Path, params: dict, name: str) -> Path:
    cfg = yaml.safe_load((synth_dir / "region.yaml").read_text())
    cfg["params"] = params
    p = synth_dir / f"{name}.yaml"
    p.write_text(yaml.safe_dump(cfg))
    return p


def test_region_tree_params_change_tree_points(synth_dir):
    from dagster import DagsterInstance, build_asset_context

    from assets.environment import TreeConfig, tree_points
    from assets.partitions import TILES
    from assets.segmentation import LayerConfig, tree_regions

    out = {}
    for name, params in [("plain", {}), ("trees", {"trees": {"crown_radius_m": 1.5}})]:
        cat, key, tile, img, dem, lm = _tile_inputs(_with_params(synth_dir, params, name))
        instance = DagsterInstance.ephemeral()
        instance.add_dynamic_partitions(TILES, cat.tile_keys())
        tr = tree_regions(build_asset_context(partition_key=key, instance=instance), LayerConfig(),
                          layer_masks=lm, regions=cat)
        pts = tree_points(build_asset_context(partition_key=key, instance=instance), TreeConfig(),
                          imagery_tile=img, elevation_tile=dem, layer_masks=lm, tree_regions=tr, regions=cat)
        out[name] = pts
    assert len(out["plain"]) > 0
    assert len(out["trees"]) > len(out["plain"])  # smaller crowns: more trees in the same canopy
    assert out["trees"]["crown_radius"].mean() < out["plain"]["crown_radius"].mean()


def test_layer_params_reach_every_asset_that_rebuilds_layers(synth_dir):
    from dagster import DagsterInstance, build_asset_context

    from assets.environment import _region_kinds
    from assets.partitions import TILES
    from assets.segmentation import LayerConfig, field_polygons, layer_params, tree_regions

    def run(params, config=None):
        cat, key, tile, img, dem, lm = _tile_inputs(_with_params(synth_dir, params, f"lay{len(params)}"))
        instance = DagsterInstance.ephemeral()
        instance.add_dynamic_partitions(TILES, cat.tile_keys())
        cfg = config or LayerConfig()
        fp = field_polygons(build_asset_context(partition_key=key, instance=instance), cfg, layer_masks=lm,
                            imagery_tile=img, regions=cat)
        tr = tree_regions(build_asset_context(partition_key=key, instance=instance), cfg, layer_masks=lm, regions=cat)
        return fp, tr, lm

    def vertices(fp):
        return sum(len(g.exterior.coords) for g in fp.geometry)

    fp0, tr0, lm = run({})
    assert len(fp0) and len(tr0)
    fp1, tr1, _ = run({"layers": {"simplify_m": 8.0, "linear_max_width_m": 1e-3}})
    assert vertices(fp1) < vertices(fp0)  # field_polygons reads params.layers
    assert set(tr1["kind"]) == {"clustered"}  # tree_regions reads params.layers
    _, tr2, _ = run({"layers": {"linear_max_width_m": 1e4, "linear_min_elongation": 1e-3}})
    assert set(tr2["kind"]) == {"linear"}
    # the run config reaches tree_regions too, not only layer_masks
    _, tr3, _ = run({}, LayerConfig(linear_max_width_m=1e4, linear_min_elongation=1e-3))
    assert set(tr3["kind"]) == {"linear"}
    # tree kinds of the halo regions (tree_points) use the region's layer params
    for lay, kind in [({"linear_max_width_m": 1e-3}, "clustered"),
                      ({"linear_max_width_m": 1e4, "linear_min_elongation": 1e-3}, "linear")]:
        cfg = region_from_dict({"name": "r", "imagery": "x.tif", "params": {"layers": lay}})
        kinds = _region_kinds(lm, tr0.iloc[:0], layer_params(cfg))
        assert kinds and set(kinds.values()) == {kind}


# ----------------------------------------------------------------------------- code versions


def test_code_version_is_content_not_location(tmp_path):
    from farm_pipeline.scene import render
    from farm_pipeline.core import versioning

    src = Path(render.__file__).read_text()
    copy = tmp_path / "moved" / "renderer_elsewhere.py"
    copy.parent.mkdir()
    copy.write_text(src.replace("\n", "   \r\n"))  # trailing spaces and CRLF: normalised away
    fake = type(render)("somewhere.renderer_elsewhere")  # the same code, moved and renamed
    fake.__file__ = str(copy)
    assert code_version(fake) == code_version(render)
    assert code_version(render, params={"a": 1}) != code_version(render)
    copy.write_text(src + "\n# an edit\n")
    assert code_version(fake) != code_version(render)
    from farm_pipeline.scene import plants
    from farm_pipeline.scene import build as scene
    from farm_pipeline.scene import terrain
    assert code_version(scene, plants, terrain) == code_version(terrain, scene, plants)
    assert versioning.module_digest(render) != versioning.module_digest(scene)


_VERSIONS_SCRIPT = r"""
import json, sys
import farm_pipeline.core.versioning as v
edited = set(sys.argv[1:])
_orig = v._module_source
v._module_source = lambda m: _orig(m) + ("\n# edited\n" if m.__name__ in edited else "")
from assets.definitions import defs
g = defs.get_repository_def().asset_graph
print("VERSIONS=" + json.dumps({k.to_user_string(): g.get(k).code_version for k in g.get_all_asset_keys()}))
"""


def _versions(*edited: str) -> dict:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "EGL_PLATFORM": "surfaceless", "PYTHONWARNINGS": "ignore"}
    out = subprocess.run([sys.executable, "-c", _VERSIONS_SCRIPT, *edited], cwd=ROOT, env=env,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-3000:]
    line = [x for x in out.stdout.splitlines() if x.startswith("VERSIONS=")][-1]
    return json.loads(line[len("VERSIONS="):])


@pytest.fixture(scope="module")
def versions():
    return {"before": _versions(), "render": _versions("farm_pipeline.scene.render"),
            "strands": _versions("farm_pipeline.fields.strands")}


def test_editing_a_stage_module_changes_only_its_assets_version(versions):
    """Editing render.py changes topdown_render's code version and nothing else; editing the
    strand tracer changes the strands asset only."""
    before = versions["before"]
    assert {k for k in before if before[k] != versions["render"][k]} == {"topdown_render"}
    assert {k for k in before if before[k] != versions["strands"][k]} == {"strands"}
    for k, v in before.items():  # every materialisable asset has a derived (hexadecimal) version
        if v is not None:
            assert len(v) == 16 and int(v, 16) >= 0, k


def test_editing_render_marks_render_and_downstream_stale(versions, tmp_path):
    """Dagster staleness on a real instance: materialise the asset graph around topdown_render
    (stand-ins with the real keys and the real code versions), then load it with render.py
    edited: topdown_render is stale by its code version and tile_scene (upstream) fresh; once
    the render is redone, fidelity_metrics (downstream) is stale and tile_scene still fresh."""
    from dagster import AssetKey, DagsterInstance, asset, materialize
    from dagster._core.definitions.data_version import StaleStatus
    from dagster._utils.test.data_versions import get_stale_status_resolver  # as assets/edit_cli.py does

    def graph(v):
        @asset(key="tile_scene", code_version=v["tile_scene"])
        def ts():
            return 1

        @asset(key="topdown_render", code_version=v["topdown_render"], deps=["tile_scene"])
        def tr():
            return 1

        @asset(key="fidelity_metrics", code_version=v["fidelity_metrics"], deps=["topdown_render"])
        def fm():
            return 1

        return [ts, tr, fm]

    instance = DagsterInstance.ephemeral()
    assert materialize(graph(versions["before"]), instance=instance).success
    edited = graph(versions["render"])
    resolver = get_stale_status_resolver(instance, edited)
    assert resolver.get_status(AssetKey("tile_scene")) == StaleStatus.FRESH
    assert resolver.get_status(AssetKey("topdown_render")) == StaleStatus.STALE
    causes = {(c.asset_key.to_user_string(), c.category.name)
              for c in resolver.get_stale_causes(AssetKey("topdown_render"))}
    assert causes == {("topdown_render", "CODE")}
    # "materialize stale": the render is redone, so its downstream is stale, the scene is not
    assert materialize(edited, selection=["topdown_render"], instance=instance).success
    resolver = get_stale_status_resolver(instance, edited)
    assert resolver.get_status(AssetKey("tile_scene")) == StaleStatus.FRESH
    assert resolver.get_status(AssetKey("topdown_render")) == StaleStatus.FRESH
    assert resolver.get_status(AssetKey("fidelity_metrics")) == StaleStatus.STALE


def test_strands_memo_key_follows_the_code(monkeypatch):
    from farm_pipeline.core import versioning
    from farm_pipeline.fields import layout as plm

    v0 = plm._memo_version()
    orig = versioning._module_source
    monkeypatch.setattr(versioning, "_module_source",
                        lambda m: orig(m) + ("\n# edit\n" if m.__name__ == "farm_pipeline.fields.dense" else ""))
    assert plm._memo_version() != v0


def test_appearance_key_uses_the_same_helper(monkeypatch):
    from farm_pipeline.core import croptable
    from farm_pipeline.scene import plants
    from farm_pipeline.scene import render
    from farm_pipeline.scene import build as scene
    from farm_pipeline.fields import appearance
    from farm_pipeline.fields import placement as crops

    appearance._plants_source_digest.cache_clear()
    try:
        assert appearance._plants_source_digest() == code_version(plants, croptable, crops, scene, render)
    finally:
        appearance._plants_source_digest.cache_clear()

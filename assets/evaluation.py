"""Evaluation assets (paper sec. 8.1, Table 2): per-tile fidelity of the top-down render and a
region summary.

* ``fidelity_metrics`` (per tile): PSNR, SSIM, MS-SSIM, LPIPS (when local weights are
  configured, else None), row-direction agreement, tree-cover agreement of
  ``topdown_render`` against ``imagery_tile`` over the tile core
  (:func:`farm_pipeline.evaluation.metrics.fidelity_metrics`). Stored as JSON.
* ``fidelity_summary`` (unpartitioned): mean / min / max of every metric over the tiles
  whose ``fidelity_metrics`` JSON exists. It reads only those small JSON files under the
  IO manager's root (never the rasters) and only for registered tile keys, so it stays
  cheap for regions of thousands of tiles. Partition keys that are not tile keys (``../x``,
  a final newline) are skipped with a warning, never turned into a path.
"""

import json

import numpy as np
from dagster import AssetExecutionContext, MetadataValue, asset

from farm_pipeline.evaluation import metrics as evaluate
from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.core.params import FidelityParams
from farm_pipeline.core.tiles import KEY_RE
from farm_pipeline.core.versioning import code_version
from resources.regions import RegionCatalog

from .common import add_metadata, fail_fast, preview_md, run_config, stage_params, tile_metadata, tile_of, timer
from .partitions import TILES, tiles_partitions
from .region_state import region_deps

_VERSION = code_version(evaluate, params=FidelityParams)

FidelityConfig = run_config(
    "FidelityConfig", FidelityParams,
    ["lpips_net", "lpips_backbone_weights", "lpips_linear_weights", "row_tolerance_deg", "row_min_coherence",
     "row_min_support"],
    doc="Evaluation settings; LPIPS needs both weight files on local disk (nothing is downloaded).")


def _lpips(config: FidelityParams):
    env = evaluate.LPIPSConfig.from_env()
    cfg = evaluate.LPIPSConfig(net=config.lpips_net if config.lpips_net else env.net,
                               backbone_weights=config.lpips_backbone_weights or env.backbone_weights,
                               linear_weights=config.lpips_linear_weights or env.linear_weights)
    return evaluate.load_lpips(cfg)


def _core(raster: GeoRaster, bounds, name: str) -> np.ndarray:
    """The ``(bands, h, w)`` part of ``raster`` covering the tile core ``bounds``."""
    data = raster.data
    try:
        rs, cs = evaluate.slices_of_bounds(raster.transform, bounds, data.shape[1:])
    except InputError as exc:
        raise InputError(name, f"does not cover the tile core on its pixel grid: {exc.problem}") from None
    return data[:, rs, cs]


@asset(partitions_def=tiles_partitions, group_name="evaluation", code_version=_VERSION,
       description="PSNR / SSIM / MS-SSIM / LPIPS (or None) and structural measures (row-direction agreement, "
                   "tree cover) of the top-down render against the imagery, over the tile core (sec. 8.1).")
@fail_fast
def fidelity_metrics(context: AssetExecutionContext, config: FidelityConfig, regions: RegionCatalog,
                     topdown_render: GeoRaster, imagery_tile: GeoRaster, layer_masks: GeoRaster) -> dict:
    cfg, tile = tile_of(context, regions)
    p = stage_params(cfg.params.evaluation, config)
    bounds = tile.core_bounds
    with timer() as t:
        img = _core(imagery_tile, bounds, "imagery_tile")
        ren = _core(topdown_render, bounds, "topdown_render")
        valid = None
        if imagery_tile.valid is not None:
            rs, cs = evaluate.slices_of_bounds(imagery_tile.transform, bounds, imagery_tile.valid.shape)
            valid = imagery_tile.valid[rs, cs]
        lm = _core(layer_masks, bounds, "layer_masks")
        fids = lm[layer_masks.band_names.index("field_id")]
        trees = (lm[layer_masks.band_names.index("tree_region_id")] if "tree_region_id" in layer_masks.band_names
                 else None)
        wet = (lm[layer_masks.band_names.index("class")] == 3) if "water_id" in layer_masks.band_names else None
        lp, note = _lpips(p)
        rgb_img = np.ascontiguousarray(np.moveaxis(img[:3], 0, -1)).astype(np.uint8)
        rgb_ren = np.ascontiguousarray(np.moveaxis(ren[:3], 0, -1)).astype(np.uint8)
        m = evaluate.fidelity_metrics(rgb_ren, rgb_img, pixel_size=imagery_tile.pixel_size, valid=valid,
                                      field_ids=fids, tree_region_ids=trees, water_mask=wet, lpips=lp,
                                      lpips_note=note,
                                      row_tolerance_deg=p.row_tolerance_deg,
                                      row_min_coherence=p.row_min_coherence,
                                      row_min_support=p.row_min_support)
    m["tile"] = tile.key
    m["psnr"] = None if not np.isfinite(m["psnr"]) else m["psnr"]  # JSON has no inf: identical -> None + note
    if m["psnr"] is None:
        m["notes"].append("PSNR infinite: render identical to the image")
    side = np.concatenate([rgb_img, rgb_ren], axis=1)
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "psnr_db": MetadataValue.float(float(m["psnr"])) if m["psnr"] is not None else MetadataValue.text("inf"),
        "ms_ssim": MetadataValue.float(float(m["ms_ssim"])) if m["ms_ssim"] is not None else MetadataValue.text("n/a"),
        "lpips": MetadataValue.float(float(m["lpips"])) if m["lpips"] is not None else MetadataValue.text("n/a"),
        "row_direction_agreement": (MetadataValue.float(float(m["row_direction_agreement"]))
                                    if m["row_direction_agreement"] is not None else MetadataValue.text("n/a")),
        "notes": MetadataValue.json(m["notes"]),
        "preview": preview_md(side, "image | render", max_size=320),
    })
    return m


@asset(group_name="evaluation", code_version=_VERSION, deps=region_deps("fidelity_metrics"),
       required_resource_keys={"io_manager"},
       description="Region-level summary of fidelity_metrics (mean/min/max per metric) from the per-tile JSON "
                   "files; reads no raster.")
@fail_fast
def fidelity_summary(context: AssetExecutionContext) -> dict:
    root = getattr(context.resources.io_manager, "root", None)
    if root is None:
        raise ValueError("fidelity_summary needs the FarmArtifactIOManager (with a root folder) as io_manager")
    from upath import UPath

    folder = UPath(root) / "fidelity_metrics"
    keys = context.instance.get_dynamic_partitions(TILES)
    # A partition key becomes a path here: only real tile keys (no "/", "..", newline) are read, so
    # a key added from the UI or a sensor such as "../../x" can never reach outside the root.
    bad = [k for k in keys if not KEY_RE.fullmatch(k)]
    if bad:
        context.log.warning(f"fidelity_summary: skipped {len(bad)} partition key(s) that are not tile keys "
                            f"'<region>__c<col>_r<row>': {', '.join(repr(k) for k in bad[:10])}")
    per_tile, missing = {}, 0
    for k in keys:
        if not KEY_RE.fullmatch(k):
            continue
        p = folder / f"{k}.json"
        if p.exists():
            per_tile[k] = json.loads(p.read_text())
        else:
            missing += 1
    out = evaluate.summarise_metrics(per_tile)
    out["tiles_without_metrics"] = missing
    out["by_region"] = {}
    for reg in sorted({k.split("__")[0] for k in per_tile}):
        out["by_region"][reg] = evaluate.summarise_metrics({k: v for k, v in per_tile.items()
                                                             if k.split("__")[0] == reg})
    add_metadata(context, {
        "tiles": len(per_tile),
        "tiles_without_metrics": missing,
        "invalid_partition_keys_skipped": len(bad),
        **{f"{k}_mean": (MetadataValue.float(float(out[k]["mean"])) if out[k]["mean"] is not None
                         else MetadataValue.text("n/a"))
           for k in ("psnr", "ms_ssim", "lpips", "row_direction_agreement", "tree_cover_iou")},
    })
    return out


ASSETS = [fidelity_metrics, fidelity_summary]

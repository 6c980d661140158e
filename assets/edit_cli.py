"""Command line: apply an edit to a region and rebuild only what it touches.

    python -m assets.edit_cli data_samples/naip_kansas/region.yaml field --tile naip_kansas__c000_r000 \
        --field-id 3 --crop corn --row-spacing 0.9
    python -m assets.edit_cli data_samples/naip_kansas/region.yaml field --at 322100 4301000 --vitality-offset -0.2
    python -m assets.edit_cli data_samples/naip_kansas/region.yaml region --tree-spacing 9 --grass-projection 0.5
    python -m assets.edit_cli data_samples/naip_kansas/region.yaml road --points 322000,4301100 322400,4301150
    python -m assets.edit_cli data_samples/naip_kansas/region.yaml rebuild     # after editing the file by hand

The edit is written to the region's edits file (``edits:`` in its config; created beside the
config as ``edits.yaml`` if the config names none and ``--edits`` is not given). Then the
edit sources (``field_crop_edits``, ``field_layout_edits``, ``tile_edits``: assets/edits.py)
are observed, and for each touched tile only the assets downstream of the sources whose
part of the edit changed are re-materialised (a row-spacing edit rebuilds strands, plants,
scene, render and evaluation of one tile; trees, roads and template matching stay).
"""

import argparse
import os
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _parser():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("config", help="region YAML")
    ap.add_argument("--edits", help="edits file (default: the config's 'edits', else edits.yaml beside it)")
    ap.add_argument("--no-rebuild", action="store_true", help="only write the edit")
    ap.add_argument("--scene-only", action="store_true",
                    help="rebuild up to the scene and its render; leave the evaluation group (fidelity_metrics) "
                         "stale for a later 'materialize stale'")
    sub = ap.add_subparsers(dest="what", required=True)
    f = sub.add_parser("field", help="edit one field")
    f.add_argument("--tile")
    f.add_argument("--field-id", type=int)
    f.add_argument("--at", nargs=2, type=float, metavar=("X", "Y"))
    f.add_argument("--crop")
    f.add_argument("--row-spacing", type=float, dest="row_spacing_m")
    f.add_argument("--plant-spacing", type=float, dest="plant_spacing_m")
    f.add_argument("--growth-stage", type=int)
    f.add_argument("--vitality-offset", type=float)
    r = sub.add_parser("region", help="edit region-wide parameters")
    r.add_argument("--tree-count", type=int)
    r.add_argument("--cluster-weights", type=float, nargs="+")
    r.add_argument("--tree-spacing", type=float, dest="tree_spacing_m")
    r.add_argument("--grass-projection", type=float)
    rd = sub.add_parser("road", help="add a user-drawn road polyline (hint)")
    rd.add_argument("--points", nargs="+", required=True, help="x,y pairs in the imagery CRS")
    rd.add_argument("--width", type=float, default=6.0, dest="width_m")
    sub.add_parser("rebuild", help="rebuild what the current edits file changed")
    return ap


def apply_edit(edits, args):
    """Return a new Edits with the edit from parsed ``args`` applied (validated)."""
    from farm_pipeline.edits import Edits, FieldEdit, RegionEdit, RoadHint

    data = edits.model_dump(mode="python")
    if args.what == "field":
        fe = FieldEdit(tile=args.tile, field_id=args.field_id, at=tuple(args.at) if args.at else None,
                       crop=args.crop, row_spacing_m=args.row_spacing_m, plant_spacing_m=args.plant_spacing_m,
                       growth_stage=args.growth_stage, vitality_offset=args.vitality_offset)
        same = [i for i, f in enumerate(edits.fields) if (f.tile, f.field_id, f.at) == (fe.tile, fe.field_id, fe.at)]
        fields = list(edits.fields)
        if same:  # merge into the existing entry for this field
            merged = {**fields[same[0]].model_dump(exclude_none=True), **fe.model_dump(exclude_none=True)}
            if fe.growth_stage is not None:
                merged.pop("vitality_offset", None)
            if fe.vitality_offset is not None:
                merged.pop("growth_stage", None)
            fields[same[0]] = FieldEdit(**merged)
        else:
            fields.append(fe)
        data["fields"] = fields
    elif args.what == "region":
        cur = edits.region.model_dump(exclude_none=True)
        for k in ("tree_count", "cluster_weights", "tree_spacing_m", "grass_projection"):
            v = getattr(args, k)
            if v is not None:
                cur[k] = tuple(v) if isinstance(v, list) else v
        data["region"] = RegionEdit(**cur)
    elif args.what == "road":
        pts = tuple(tuple(float(c) for c in p.split(",")) for p in args.points)
        data["roads"] = list(edits.roads) + [RoadHint(points=pts, width_m=args.width_m)]
    return Edits.model_validate(data)


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    os.environ.setdefault("DAGSTER_HOME", str(REPO / "dagster_home"))
    from farm_pipeline.config import load_region
    from farm_pipeline.edits import load_edits, save_edits, tile_edits_version
    from farm_pipeline.errors import FarmSceneError
    from pydantic import ValidationError

    cfg_path = Path(args.config).resolve()
    try:
        cfg = load_region(cfg_path)
        edits_path = Path(args.edits) if args.edits else Path(cfg.edits_path or cfg_path.parent / "edits.yaml")
        if cfg.edits_path is None and not args.edits and args.what != "rebuild":
            print(f"note: {cfg_path.name} names no edits file; add 'edits: {edits_path.name}' to it so the "
                  "pipeline reads it", file=sys.stderr)
        old = load_edits(edits_path) if edits_path.exists() else load_edits(None)
        new = apply_edit(old, args) if args.what != "rebuild" else old
    except (FarmSceneError, ValidationError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    touched = None
    if args.what != "rebuild":
        from assets.edits import SOURCE_PARTS
        from farm_pipeline.raster_io import region_grid

        _, grid = region_grid(cfg)
        touched = {}  # tile -> the edit sources whose part changed there
        for t in grid.tiles():
            srcs = [name for name, parts in SOURCE_PARTS.items()
                    if tile_edits_version(old, t, parts) != tile_edits_version(new, t, parts)]
            if srcs:
                touched[t.key] = srcs
        save_edits(new, edits_path)
        print(f"wrote {edits_path}; the edit touches {len(touched)} tile(s)")
    if args.no_rebuild:
        return 0
    os.environ["FARM_REGIONS"] = str(cfg_path)
    return rebuild(cfg.name, touched, scene_only=args.scene_only)


def _downstream(graph, sources, scene_only: bool = False) -> list:
    from dagster import AssetKey, AssetSelection

    from assets.definitions import TILE_ASSET_KEYS

    sel = AssetSelection.assets(*[AssetKey(s) for s in sources]).downstream(include_self=False)
    if scene_only:
        sel = sel - AssetSelection.groups("evaluation")
    keys = sel.resolve(graph)
    return sorted((k for k in keys if k in set(TILE_ASSET_KEYS)), key=lambda k: k.to_user_string())


def rebuild(region: str, touched: dict[str, list[str]] | None = None, scene_only: bool = False) -> int:
    """Observe the edit sources and re-materialise, per touched tile, what their changes reach.

    ``touched`` maps tile key -> the edit sources whose part changed there; by default, the
    tiles where any asset downstream of an edit source is stale (and those stale assets'
    sources).
    """
    from dagster import DagsterInstance

    from assets.definitions import RESOURCES, defs
    from assets.edits import EDIT_SOURCES, SOURCE_PARTS
    from assets.registry import TILE_JOB_NAME, register_tiles
    from dagster._core.definitions.observe import observe
    from dagster._core.definitions.data_version import StaleStatus

    instance = DagsterInstance.get()
    catalog = RESOURCES["regions"]
    keys = register_tiles(instance, catalog, region)
    observe(EDIT_SOURCES, instance=instance, resources={"regions": catalog})
    graph = defs.resolve_asset_graph()
    if not _downstream(graph, SOURCE_PARTS):
        print("no asset depends on the edit sources yet; nothing to rebuild")
        return 0
    if touched is None:
        resolver = _stale_resolver(instance, defs)
        touched = {}
        for k in keys:
            srcs = [s for s in SOURCE_PARTS
                    if any(resolver.get_status(a, k) == StaleStatus.STALE for a in _downstream(graph, [s]))]
            if srcs:
                touched[k] = srcs
    if not touched:
        print("nothing to rebuild: no tile's edits changed")
        return 0
    print(f"rebuilding {len(touched)} tile(s): {', '.join(touched)}")
    job = defs.resolve_job_def(TILE_JOB_NAME)
    failed = 0
    for k, srcs in touched.items():
        sel = _downstream(graph, srcs, scene_only)
        res = job.execute_in_process(partition_key=k, instance=instance, raise_on_error=False,
                                     asset_selection=sel,
                                     run_config={"loggers": {"console": {"config": {"log_level": "WARNING"}}}})
        print(f"  {k}: {'ok' if res.success else 'FAILED'} ({len(sel)} assets from {', '.join(srcs)})")
        failed += not res.success
    return 1 if failed else 0


def _stale_resolver(instance, defs):
    from dagster._core.definitions.assets.graph.asset_graph import AssetGraph  # noqa: F401
    from dagster._utils.test.data_versions import get_stale_status_resolver

    return get_stale_status_resolver(instance, list(defs.assets) + list(defs.asset_checks or []))


if __name__ == "__main__":
    sys.exit(main())

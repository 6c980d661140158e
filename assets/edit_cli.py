"""Command line: apply an edit to a region and rebuild only what it touches.

    python -m assets.edit_cli data_samples/naip_kansas/region.yaml field --tile naip_kansas__c000_r000 \
        --field-id 3 --crop corn --row-spacing 0.9
    python -m assets.edit_cli data_samples/naip_kansas/region.yaml field --at 322100 4301000 --vitality-offset -0.2
    python -m assets.edit_cli data_samples/naip_kansas/region.yaml region --tree-spacing 9 --grass-projection 0.5
    python -m assets.edit_cli data_samples/naip_kansas/region.yaml road --points 322000,4301100 322400,4301150
    python -m assets.edit_cli data_samples/naip_kansas/region.yaml rebuild     # after editing the file by hand

The edit is checked first, and refused (exit status 2, nothing written) when it names a crop
that is not in the region's crop table (``crops.yaml`` plus the config's ``crops:``), a tile
that is not one of the region's, a field id that is not in the tile's ``field_polygons`` (so
the tile must have been materialised), a point outside the region, or a non-finite number.
The edit is written to the region's edits file (``edits:`` in its config; created when it does
not exist yet). A config that names no edits file is refused (the pipeline would never read
the edit) unless ``--edits`` is given. Then the
edit sources (``field_crop_edits``, ``field_layout_edits``, ``tile_edits``: assets/edits.py)
are observed, and for each touched tile only the assets downstream of the sources whose
part of the edit changed are re-materialised (a row-spacing edit rebuilds strands, plants,
scene, render and evaluation of one tile; trees, roads and template matching stay). When the
region was run in two phases (``region_fields`` / ``region_road_graph`` materialised), those are
then re-run, every tile's cut of them re-cut (cheap), and the tiles whose cut changed re-run
what follows it: an edit of a field crossing a seam reaches all its parts (docs/REGION.md §7).
Tiles of other regions in the Dagster instance are left alone.  Dagster's log is shown
from warnings up; ``-v`` shows its debug log.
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
    ap.add_argument("-v", "--verbose", action="store_true", help="show Dagster's debug log of the observation "
                                                                  "and the rebuild (default: warnings only)")
    ap.add_argument("--scene-only", action="store_true",
                    help="rebuild up to the scene and its render, leaving the evaluation group (fidelity_metrics) "
                         "stale (the default now: evaluation is off the production path; kept for old scripts)")
    ap.add_argument("--evaluate", action="store_true",
                    help="also re-run the evaluation (fidelity_metrics, farm_eval_job) of the touched tiles")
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
    """Return a new Edits with the edit from parsed ``args`` applied (validated).

    The edit is validated as part of the whole file, so an error names its key there
    (``fields.3.row_spacing_m: ...``).

    Raises
    ------
    pydantic.ValidationError
        An impossible value (the caller names the edits file).
    farm_pipeline.core.errors.ConfigError
        A field edit that changes nothing, ``--points`` that are not ``x,y`` pairs.
    """
    from farm_pipeline.editing import Edits
    from farm_pipeline.core.errors import ConfigError

    data = edits.model_dump(mode="python", exclude_none=True)
    if args.what == "field":
        fe = {k: v for k, v in dict(tile=args.tile, field_id=args.field_id, at=tuple(args.at) if args.at else None,
                                    crop=args.crop, row_spacing_m=args.row_spacing_m,
                                    plant_spacing_m=args.plant_spacing_m, growth_stage=args.growth_stage,
                                    vitality_offset=args.vitality_offset).items() if v is not None}
        if not set(fe) - {"tile", "field_id", "at"}:
            raise ConfigError("field", "a field edit must change something (--crop, --row-spacing, "
                              "--plant-spacing, --growth-stage or --vitality-offset)")
        same = [i for i, f in enumerate(edits.fields)
                if (f.tile, f.field_id, f.at) == (fe.get("tile"), fe.get("field_id"), fe.get("at"))]
        fields = data["fields"] = list(data["fields"])
        if same:  # merge into the existing entry for this field
            merged = {**fields[same[0]], **fe}
            if "growth_stage" in fe:
                merged.pop("vitality_offset", None)
            if "vitality_offset" in fe:
                merged.pop("growth_stage", None)
            fields[same[0]] = merged
        else:
            fields.append(fe)
    elif args.what == "region":
        cur = dict(data["region"])
        for k in ("tree_count", "cluster_weights", "tree_spacing_m", "grass_projection"):
            v = getattr(args, k)
            if v is not None:
                cur[k] = tuple(v) if isinstance(v, list) else v
        data["region"] = cur
    elif args.what == "road":
        try:
            pts = tuple(tuple(float(c) for c in p.split(",")) for p in args.points)
        except ValueError:
            raise ConfigError("--points", f"expected x,y pairs such as 322000,4301100, got {args.points}") from None
        data["roads"] = list(data["roads"]) + [{"points": pts, "width_m": args.width_m}]
    return Edits.model_validate(data)


def _field_ids(io_manager, tiles) -> dict[str, set[int] | None]:
    """Tile key -> the field ids of its ``field_polygons`` artifact (``None``: not materialised yet)."""
    from dagster import AssetKey, StaticPartitionsDefinition, build_input_context

    from farm_pipeline.core.errors import InputError

    out: dict[str, set[int] | None] = {}
    for k in sorted(tiles):
        ctx = build_input_context(asset_key=AssetKey("field_polygons"), partition_key=k,
                                  asset_partitions_def=StaticPartitionsDefinition([k]))
        try:
            df = io_manager.load_input(ctx)
        except InputError:  # the IO manager's "artifact not found; materialise the upstream asset first"
            out[k] = None
            continue
        out[k] = {int(f) for f in df["field_id"]} if df is not None and len(df) else set()
    return out


def _defs(cfg_path):
    """The code location's Definitions serving only this region (artifacts: $FARM_ARTIFACT_ROOT)."""
    from assets.definitions import build_defs
    from resources import FarmArtifactIOManager, RegionCatalog

    return build_defs(regions=RegionCatalog(region_configs=[str(cfg_path)]), io_manager=FarmArtifactIOManager())


def main(argv=None, *, defs=None, instance=None) -> int:
    """Apply one edit and rebuild what it touches; ``defs`` / ``instance``: those of a warm caller
    (:mod:`assets.edit_service`), else built and opened here."""
    args = _parser().parse_args(argv)
    os.environ.setdefault("DAGSTER_HOME", str(REPO / "dagster_home"))
    from farm_pipeline.core.config import load_region
    from farm_pipeline.editing import check_edits, check_field_ids, load_edits, save_edits, tile_edits_version
    from farm_pipeline.core.errors import ConfigError, FarmSceneError, validation_problems
    from farm_pipeline.io.raster import region_grid
    from pydantic import ValidationError

    cfg_path = Path(args.config).resolve()
    try:
        cfg = load_region(cfg_path)
        edits_path = Path(args.edits) if args.edits else Path(cfg.edits_path or cfg_path.parent / "edits.yaml")
        if cfg.edits_path is None and args.what != "rebuild":
            if not args.edits:
                # the pipeline reads only the file the config names: writing one it never reads
                # and rebuilding would report success for an edit that changes nothing
                print(f"error: {cfg_path}: names no edits file, so the pipeline would not read this edit; "
                      f"add 'edits: {edits_path.name}' to it (or pass --edits FILE and name it there)",
                      file=sys.stderr)
                return 2
            print(f"note: {cfg_path.name} names no edits file; add 'edits: {edits_path.name}' to it so the "
                  "pipeline reads it", file=sys.stderr)
        old = load_edits(edits_path) if edits_path.exists() else load_edits(None)
        try:
            new = apply_edit(old, args) if args.what != "rebuild" else old
        except ValidationError as exc:
            raise ConfigError(edits_path, "invalid edit: " + validation_problems(exc)) from None
        # refuse, before anything is written, what would be a silent no-op or wrong:
        # unknown crops, tiles not of this region's grid, points outside it, unknown field ids
        _, grid = region_grid(cfg)
        check_edits(new, cfg, edits_path, grid=grid)
        # field ids against the tiles' field_polygons: the new entry's (its tile must have been
        # materialised), and after a hand edit ('rebuild') those of every tile that has them
        by_id = {i for i, f in enumerate(new.fields) if f.tile is not None}
        changed = {i for i in by_id if new.fields[i] not in old.fields}
        if changed or (args.what == "rebuild" and by_id):
            from resources import FarmArtifactIOManager

            check = changed or by_id
            ids = _field_ids(FarmArtifactIOManager(), {new.fields[i].tile for i in check})
            if args.what == "rebuild":
                ids = {k: v for k, v in ids.items() if v is not None}
            check_field_ids(new, ids, edits_path, only=check)
    except (FarmSceneError, ValidationError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    touched = None
    if args.what != "rebuild":
        from assets.edits import SOURCE_PARTS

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
    return rebuild(cfg.name, touched, scene_only=not args.evaluate, defs=defs or _defs(cfg_path),
                   instance=instance, verbose=args.verbose)


def _downstream(graph, sources, scene_only: bool = False) -> list:
    from dagster import AssetKey, AssetSelection

    from assets.definitions import TILE_ASSET_KEYS

    sel = AssetSelection.assets(*[AssetKey(s) for s in sources]).downstream(include_self=False)
    if scene_only:
        sel = sel - AssetSelection.groups("evaluation")
    keys = sel.resolve(graph)
    return sorted((k for k in keys if k in set(TILE_ASSET_KEYS)), key=lambda k: k.to_user_string())


def rebuild(region: str, touched: dict[str, list[str]] | None = None, scene_only: bool = True, *,
            defs=None, instance=None, verbose: bool = False) -> int:
    """Observe the edit sources and re-materialise, per touched tile, what their changes reach.

    ``touched`` maps tile key -> the edit sources whose part changed there; by default, the
    tiles where any asset downstream of an edit source is stale (and those stale assets'
    sources).  With ``scene_only=False`` the touched tiles' evaluation (``farm_eval_job``) is re-run
    after their product assets.  ``defs`` (default: the code location's) must serve ``region``; the instance
    (default: ``DagsterInstance.get()``) may also hold other regions' tiles (left alone).
    """
    from dagster import DagsterInstance

    from assets.edits import EDIT_SOURCES, SOURCE_PARTS
    from assets.registry import EVAL_JOB_NAME, TILE_JOB_NAME, register_tiles
    from dagster._core.definitions.observe import observe
    from dagster._core.definitions.data_version import StaleStatus

    if defs is None:
        from assets.definitions import defs
    instance = instance or DagsterInstance.get()
    catalog = defs.resources["regions"]
    level = "DEBUG" if verbose else "WARNING"
    keys = register_tiles(instance, catalog, region)
    observe(EDIT_SOURCES, instance=instance, resources={"regions": catalog},
            run_config={"loggers": {"console": {"config": {"log_level": level}}}})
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
                                     run_config={"loggers": {"console": {"config": {"log_level": level}}}})
        print(f"  {k}: {'ok' if res.success else 'FAILED'} ({len(sel)} assets from {', '.join(srcs)})")
        failed += not res.success
        if res.success and not scene_only:
            res = defs.resolve_job_def(EVAL_JOB_NAME).execute_in_process(
                partition_key=k, instance=instance, raise_on_error=False,
                run_config={"loggers": {"console": {"config": {"log_level": level}}}})
            print(f"  {k}: evaluation {'ok' if res.success else 'FAILED'}")
            failed += not res.success
    failed += _region_step(defs, instance, keys, graph, scene_only, level)
    return 1 if failed else 0


def _region_step(defs, instance, keys, graph, scene_only: bool, level: str) -> int:
    """After the touched tiles: the region assets that tiles read back (``region_fields``,
    ``region_road_graph``; only those already materialised, i.e. a region run two-phase), the
    tiles' cuts of them (``tile_fields``, ``tile_roads``: cheap, every tile of the region), then
    the assets downstream of a cut in the tiles where a cut changed (docs/REGION.md §7): an edit
    of a field crossing a seam reaches the other parts of the field. Returns how many runs failed."""
    from dagster import AssetKey
    from dagster._core.definitions.data_version import StaleStatus

    from assets.definitions import FEEDING_REGION_KEYS, REGION_JOB_NAME
    from assets.rebuild import CUT_ASSETS
    from assets.registry import TILE_JOB_NAME

    feeding = [k for k in FEEDING_REGION_KEYS if instance.get_latest_materialization_event(k) is not None]
    if not feeding:
        return 0
    rc = {"loggers": {"console": {"config": {"log_level": level}}}}
    res = defs.resolve_job_def(REGION_JOB_NAME).execute_in_process(
        instance=instance, raise_on_error=False, asset_selection=feeding, run_config=rc,
        tags={"farm/trigger": "edit"})
    print(f"  region: {', '.join(k.to_user_string() for k in feeding)}: {'ok' if res.success else 'FAILED'}")
    if not res.success:
        return 1
    job = defs.resolve_job_def(TILE_JOB_NAME)
    cuts = [AssetKey(c) for c in CUT_ASSETS if AssetKey(c) in set(graph.get_all_asset_keys())]
    failed = 0
    for k in keys:
        failed += not job.execute_in_process(partition_key=k, instance=instance, raise_on_error=False,
                                             asset_selection=cuts, run_config=rc).success
    resolver = _stale_resolver(instance, defs)
    down = _downstream(graph, CUT_ASSETS, scene_only)
    for k in keys:
        sel = [a for a in down if resolver.get_status(a, k) == StaleStatus.STALE]
        if sel:
            res = job.execute_in_process(partition_key=k, instance=instance, raise_on_error=False,
                                         asset_selection=sel, run_config=rc)
            print(f"  {k}: {'ok' if res.success else 'FAILED'} ({len(sel)} assets: its cut of the region changed)")
            failed += not res.success
    return failed


def _stale_resolver(instance, defs):
    from dagster._core.definitions.assets.graph.asset_graph import AssetGraph  # noqa: F401
    from dagster._utils.test.data_versions import get_stale_status_resolver

    return get_stale_status_resolver(instance, list(defs.assets) + list(defs.asset_checks or []))


if __name__ == "__main__":
    sys.exit(main())

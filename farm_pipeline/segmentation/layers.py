"""The layers of a farm scene: fields, trees and background (paper sections 3 and 4).

After region proposal (:mod:`.segment`) and classification (:mod:`.classify`, eq. (1)),
the image is divided into a *field layer*, a *tree layer* and a *background layer*
(roads and grassland, handled by the roads / grass stages). This module turns the
classified regions into

* ``class_map`` (0 background, 1 field, 2 tree, 3 water, 4 built-up: the water and built-up
  layers are extensions beyond the paper, laid over the other layers by :func:`with_water`
  and :func:`with_built`),
* ``field_ids``: one id per field region (each field mask ``M_n`` of eq. (2)), numbered
  by position (centroid row, then column) so ids do not depend on proposer internals,
* ``tree_region_ids``: connected tree areas, each classified *clustered* (woodlot,
  farmstead windbreak) or *linear* (tree line along a road or field edge) by shape: the
  typical crown-belt width (twice the median distance-transform value on the skeleton)
  and the elongation (skeleton length / width),
* ``background``: valid pixels that are neither field nor tree,
* polygon tables in pixel space (corner coordinates), converted to GeoDataFrames with
  :func:`to_geodataframes`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np
import pandas as pd
from scipy import ndimage as ndi
from pydantic import Field

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import Bounds
from farm_pipeline.core.params_base import ParamsModel

__all__ = [
    "CLASS_BACKGROUND",
    "CLASS_FIELD",
    "CLASS_TREE",
    "CLASS_WATER",
    "LayerParams",
    "Layers",
    "build_layers",
    "to_geodataframes",
    "tree_kind",
    "layers_from_rasters",
    "preview_regions",
    "preview_classes",
    "CLASS_COLOURS",
    "with_water",
    "with_built",
    "CLASS_BUILT",
]

CLASS_BACKGROUND, CLASS_FIELD, CLASS_TREE, CLASS_WATER = 0, 1, 2, 3
#: built-up: farmstead buildings and yards (band ``building_id`` > 0 on the footprints)
CLASS_BUILT = 4
_NAME_TO_CLASS = {"background": CLASS_BACKGROUND, "field": CLASS_FIELD, "tree": CLASS_TREE}


class LayerParams(ParamsModel):
    """Thresholds of the layer builder (metres / m²).

    Attributes
    ----------
    min_field_m2 : float
        Field regions smaller than this become background (slivers).
    min_tree_m2 : float
        Tree areas smaller than this become background (a lone bush).
    linear_max_width_m : float
        A tree area at most this wide (crown belt width) ...
    linear_min_elongation : float
        ... and at least this many times longer than wide is *linear*.
    simplify_m : float
        Douglas-Peucker tolerance of the output polygons, in metres.
    trim_edge_m : float
        Field edge trimming: pixels within this distance of a field region's border whose
        colour is an outlier (``trim_z`` robust standard deviations in CIE Lab) with
        respect to the region's interior become background -- the grass margins, verges
        and track edges that region boundaries at the proposer's working resolution
        absorb. 0 disables it (and it needs ``rgb``).
    trim_z : float
    """

    section = "layers"

    min_field_m2: float = Field(200.0, ge=0, description="smaller field regions become background")
    min_tree_m2: float = Field(20.0, ge=0, description="smaller tree areas become background")
    linear_max_width_m: float = Field(25.0, gt=0, description="max width of a linear tree row")
    linear_min_elongation: float = Field(4.0, gt=0, description="min length/width of a tree row")
    simplify_m: float = Field(1.0, ge=0)
    trim_edge_m: float = Field(5.0, ge=0)
    trim_z: float = Field(2.0, gt=0)


@dataclass
class Layers:
    """Rasters and pixel-space polygon tables of one tile (+halo).

    Attributes
    ----------
    class_map : (H, W) uint8
    field_ids : (H, W) int32, 0 = not a field
    tree_region_ids : (H, W) int32, 0 = not a tree area
    background : (H, W) bool
    valid : (H, W) bool
    fields : DataFrame ``field_id, area_m2, region_id, geometry`` (pixel space)
    tree_regions : DataFrame ``region_id, kind, area_m2, width_m, length_m, geometry``
    pixel_size : float
    water_ids : (H, W) int32, 0 = dry (water bodies of :func:`with_water`)
    building_ids : (H, W) int32, 0 = no building (footprints of :func:`with_built`; the
        rest of ``class_map == CLASS_BUILT`` is yard)
    """

    class_map: np.ndarray
    field_ids: np.ndarray
    tree_region_ids: np.ndarray
    background: np.ndarray
    valid: np.ndarray
    fields: pd.DataFrame
    tree_regions: pd.DataFrame
    pixel_size: float
    water_ids: np.ndarray | None = None
    building_ids: np.ndarray | None = None

    def __post_init__(self):
        if self.water_ids is None:
            self.water_ids = np.zeros(np.asarray(self.class_map).shape, np.int32)
        if self.building_ids is None:
            self.building_ids = np.zeros(np.asarray(self.class_map).shape, np.int32)


def _region_class_lut(region_classes, n_max: int) -> np.ndarray:
    lut = np.zeros(n_max + 1, np.uint8)
    if isinstance(region_classes, pd.DataFrame):
        if not {"region_id", "label"} <= set(region_classes.columns):
            raise InputError("region_classes", "DataFrame needs columns region_id and label")
        items = zip(region_classes["region_id"].to_numpy(), region_classes["label"].to_numpy())
    elif isinstance(region_classes, Mapping):
        items = region_classes.items()
    else:
        raise InputError("region_classes", f"expected a DataFrame or mapping, got {type(region_classes).__name__}")
    for rid, lab in items:
        rid = int(rid)
        if isinstance(lab, str):
            if lab not in _NAME_TO_CLASS:
                raise InputError("region_classes", f"unknown class {lab!r} for region {rid}")
            c = _NAME_TO_CLASS[lab]
        else:
            c = int(lab)
            if c not in (0, 1, 2):
                raise InputError("region_classes", f"class index {c} of region {rid} not in 0..2")
        if 0 < rid <= n_max:
            lut[rid] = c
    return lut


def tree_kind(mask: np.ndarray, pixel_size: float, params: LayerParams | None = None) -> tuple[str, float, float]:
    """Classify one tree area as ``clustered`` or ``linear`` by shape.

    Width = twice the median inscribed distance along the medial axis; length = medial
    axis length (pixels of the skeleton x pixel size, at least the width). Linear when
    width <= ``linear_max_width_m`` and length / width >= ``linear_min_elongation``.

    Returns
    -------
    (kind, width_m, length_m)
    """
    from skimage.morphology import skeletonize

    p = params or LayerParams()
    m = np.pad(np.asarray(mask, bool), 1)
    if not m.any():
        return "clustered", 0.0, 0.0
    dist = ndi.distance_transform_edt(m)
    sk = skeletonize(m)
    if sk.sum() == 0:
        sk = dist == dist.max()
    width = 2.0 * float(np.median(dist[sk])) * pixel_size
    length = max(float(sk.sum()) * pixel_size * 1.1, width)
    kind = "linear" if (width <= p.linear_max_width_m and length / max(width, 1e-6) >= p.linear_min_elongation) else "clustered"
    return kind, width, length


def _polygons(ids_img: np.ndarray, simplify_px: float) -> dict[int, object]:
    """Pixel-space (corner coordinates) polygons of every positive id."""
    import rasterio.features
    import shapely
    from shapely.geometry import shape

    out: dict[int, list] = {}
    if not (ids_img > 0).any():
        return {}
    for geom, val in rasterio.features.shapes(ids_img.astype(np.int32), mask=ids_img > 0, connectivity=4):
        out.setdefault(int(val), []).append(shape(geom))
    res = {}
    for k, gs in out.items():
        g = gs[0] if len(gs) == 1 else shapely.union_all(gs)
        if simplify_px > 0:
            g = g.simplify(simplify_px, preserve_topology=True)
        res[k] = g
    return res


def build_layers(
    labels: np.ndarray,
    region_classes,
    rgb: np.ndarray | None,
    pixel_size: float,
    params: LayerParams | None = None,
    valid: np.ndarray | None = None,
) -> Layers:
    """Build the field / tree / background layers from classified regions (sec. 4).

    Parameters
    ----------
    labels : ndarray (H, W) int
        Region ids from :func:`farm_pipeline.segmentation.proposals.propose_regions` (0 = invalid).
    region_classes : DataFrame or mapping
        ``region_id -> label`` ('field' | 'tree' | 'background' or 0 / 1 / 2), e.g. the
        output of :func:`farm_pipeline.segmentation.classifier.classify_regions`. Regions missing from
        it are background.
    rgb : ndarray (H, W, 3) or None
        Only checked for shape (kept for the contract; layers are decided by regions).
    pixel_size : float
        Metres per pixel.
    params : LayerParams, optional
    valid : ndarray (H, W) bool, optional
        Default ``labels > 0``.

    Returns
    -------
    Layers

    Raises
    ------
    InputError
        Bad shapes, unknown class names, non-positive pixel size.
    """
    p = params or LayerParams()
    lab = np.asarray(labels)
    if lab.ndim != 2 or not np.issubdtype(lab.dtype, np.integer):
        raise InputError("labels", f"expected an (H, W) integer label image, got {lab.dtype} {lab.shape}")
    if rgb is not None and np.asarray(rgb).shape[:2] != lab.shape:
        raise InputError("rgb", f"image shape {np.asarray(rgb).shape[:2]} does not match labels {lab.shape}")
    ps = float(pixel_size)
    if not np.isfinite(ps) or ps <= 0:
        raise InputError("pixel_size", f"must be positive, got {pixel_size!r}")
    lab = lab.astype(np.int64)
    valid = (lab > 0) if valid is None else (np.asarray(valid, bool) & (lab > 0))
    n_max = int(lab.max(initial=0))
    lut = _region_class_lut(region_classes, n_max)
    cls = np.where(valid, lut[np.clip(lab, 0, n_max)], CLASS_BACKGROUND).astype(np.uint8)
    px_area = ps * ps

    # ---- fields: one id per field region (big enough), ordered by centroid
    field_rids = np.flatnonzero(lut == CLASS_FIELD)
    field_rids = field_rids[field_rids > 0]
    counts = np.bincount(lab.ravel(), minlength=n_max + 1)
    keep = field_rids[counts[field_rids] * px_area >= p.min_field_m2]
    small = np.setdiff1d(field_rids, keep)
    if small.size:
        cls[np.isin(lab, small)] = CLASS_BACKGROUND
    field_ids = np.zeros(lab.shape, np.int32)
    if keep.size:
        rr, cc = np.indices(lab.shape)
        sr = np.bincount(lab.ravel(), weights=rr.ravel(), minlength=n_max + 1)
        sc = np.bincount(lab.ravel(), weights=cc.ravel(), minlength=n_max + 1)
        cen_r = sr[keep] / counts[keep]
        cen_c = sc[keep] / counts[keep]
        order = np.lexsort((np.round(cen_c, 1), np.round(cen_r, 1)))
        fid_lut = np.zeros(n_max + 1, np.int32)
        fid_lut[keep[order]] = np.arange(1, keep.size + 1, dtype=np.int32)
        field_ids = np.where(valid, fid_lut[np.clip(lab, 0, n_max)], 0).astype(np.int32)

    if rgb is not None and p.trim_edge_m > 0 and field_ids.any():
        trim = _edge_outliers(np.asarray(rgb), field_ids, ps, p.trim_edge_m, p.trim_z)
        field_ids[trim] = 0
        cls[trim] = CLASS_BACKGROUND

    # ---- trees: connected tree areas (adjacent tree regions form one area)
    tree_mask = cls == CLASS_TREE
    comp, nt = ndi.label(tree_mask, structure=np.ones((3, 3), bool))
    if nt:
        sizes = np.bincount(comp.ravel(), minlength=nt + 1)
        tiny = np.flatnonzero(sizes * px_area < p.min_tree_m2)
        tiny = tiny[tiny > 0]
        if tiny.size:
            cls[np.isin(comp, tiny)] = CLASS_BACKGROUND
            comp[np.isin(comp, tiny)] = 0
        comp = _sequential(comp)
    out = layers_from_rasters(cls, field_ids, comp.astype(np.int32), ps, p, valid=valid)
    if keep.size:
        fid_region = {int(fid_lut[r]): int(r) for r in keep}
        out.fields["region_id"] = [fid_region.get(int(k), 0) for k in out.fields["field_id"]]
    return out


def _edge_outliers(rgb: np.ndarray, ids: np.ndarray, pixel_size: float, band_m: float, z: float) -> np.ndarray:
    """Pixels of the border band of each id whose Lab colour is an outlier of its interior."""
    import cv2

    n = int(ids.max())
    pad = np.pad(ids, 1, mode="edge")
    c = pad[1:-1, 1:-1]
    border = (c != pad[:-2, 1:-1]) | (c != pad[2:, 1:-1]) | (c != pad[1:-1, :-2]) | (c != pad[1:-1, 2:])
    dist = ndi.distance_transform_edt(~border) * pixel_size
    band = (ids > 0) & (dist <= band_m)
    interior = (ids > 0) & ~band
    sig = max(0.0, 0.5 / pixel_size)
    img = cv2.GaussianBlur(np.ascontiguousarray(rgb[:, :, :3]), (0, 0), sig) if sig > 0.3 else rgb[:, :, :3]
    lab = cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_RGB2LAB).astype(np.float32)
    flat_i = np.where(interior, ids, 0).ravel()
    cnt = np.bincount(flat_i, minlength=n + 1).astype(np.float64)
    ok = cnt >= 30
    out = np.zeros(ids.shape, bool)
    score = np.zeros(ids.shape, np.float32)
    for ch in range(3):
        v = lab[:, :, ch].ravel().astype(np.float64)
        m = np.bincount(flat_i, weights=v, minlength=n + 1) / np.maximum(cnt, 1)
        var = np.bincount(flat_i, weights=v * v, minlength=n + 1) / np.maximum(cnt, 1) - m * m
        sd = np.sqrt(np.maximum(var, 0)) + 3.0  # floor: 3 Lab units (noise, JPEG)
        zc = np.abs(lab[:, :, ch] - m[ids].astype(np.float32)) / sd[ids].astype(np.float32)
        score = np.maximum(score, zc)
    out = band & ok[ids] & (score > z)
    # keep only outliers that reach the region border (margins), not specks inside the band
    comp, k = ndi.label(out)
    if k:
        touch = np.zeros(k + 1, bool)
        touch[np.unique(comp[out & (dist <= 1.5 * pixel_size)])] = True
        touch[0] = False
        out = touch[comp]
    return out


def _sequential(ids: np.ndarray) -> np.ndarray:
    u = np.unique(ids)
    u = u[u > 0]
    lut = np.zeros(int(ids.max(initial=0)) + 1, np.int32)
    lut[u] = np.arange(1, u.size + 1, dtype=np.int32)
    return lut[ids]


def layers_from_rasters(
    class_map: np.ndarray,
    field_ids: np.ndarray,
    tree_region_ids: np.ndarray,
    pixel_size: float,
    params: LayerParams | None = None,
    valid: np.ndarray | None = None,
    water_ids: np.ndarray | None = None,
    building_ids: np.ndarray | None = None,
) -> Layers:
    """Rebuild :class:`Layers` (polygon tables, tree kinds) from the layer rasters.

    Used by the polygon assets, which read the stored ``layer_masks`` raster. ``water_ids``
    (band ``water_id``) defaults to the water bodies of ``class_map == CLASS_WATER``.
    """
    p = params or LayerParams()
    ps = float(pixel_size)
    px_area = ps * ps
    cls = np.asarray(class_map).astype(np.uint8)
    field_ids = np.asarray(field_ids).astype(np.int32)
    tree_ids = np.asarray(tree_region_ids).astype(np.int32)
    valid = np.ones(cls.shape, bool) if valid is None else np.asarray(valid, bool)
    tree_rows = []
    nt = int(tree_ids.max(initial=0))
    if nt:
        sizes = np.bincount(tree_ids.ravel(), minlength=nt + 1)
        objs = ndi.find_objects(tree_ids)
        for k in range(1, nt + 1):
            sl = objs[k - 1]
            if sl is None:
                continue
            kind, width, length = tree_kind(tree_ids[sl] == k, ps, p)
            tree_rows.append((k, kind, float(sizes[k] * px_area), width, length))
    fpolys = _polygons(field_ids, p.simplify_m / ps)
    f_area = np.bincount(field_ids.ravel(), minlength=int(field_ids.max(initial=0)) + 1) * px_area
    fkeys = sorted(fpolys)
    fields = pd.DataFrame(
        {
            "field_id": np.array(fkeys, dtype=np.int32),
            "area_m2": [float(f_area[k]) for k in fkeys],
            "region_id": np.zeros(len(fkeys), np.int64),
            "geometry": [fpolys[k] for k in fkeys],
        }
    )
    tpolys = _polygons(tree_ids, p.simplify_m / ps)
    trees = pd.DataFrame(
        {
            "region_id": np.array([r[0] for r in tree_rows], dtype=np.int32),
            "kind": pd.Series([r[1] for r in tree_rows], dtype=object),
            "area_m2": np.array([r[2] for r in tree_rows], dtype=np.float64),
            "width_m": np.array([r[3] for r in tree_rows], dtype=np.float64),
            "length_m": np.array([r[4] for r in tree_rows], dtype=np.float64),
            "geometry": [tpolys.get(r[0]) for r in tree_rows],
        }
    )
    background = valid & (cls == CLASS_BACKGROUND)
    if water_ids is None:
        from farm_pipeline.segmentation.water import label_water_bodies

        water_ids = label_water_bodies(cls == CLASS_WATER)
    return Layers(cls, field_ids, tree_ids, background, valid, fields, trees, ps,
                  np.asarray(water_ids).astype(np.int32),
                  None if building_ids is None else np.asarray(building_ids).astype(np.int32))


def with_water(layers: Layers, water_mask: np.ndarray, params: LayerParams | None = None) -> Layers:
    """Lay the water layer over the field / tree / background layers (an extension beyond the
    paper; the mask comes from :func:`farm_pipeline.segmentation.water.detect_water`).

    Water pixels get class ``CLASS_WATER`` and lose their field / tree-region id; fields and
    tree areas keep their ids elsewhere (a field cut by a pond stays one field).  Water
    bodies are numbered by position (:func:`~farm_pipeline.segmentation.water.label_water_bodies`).
    """
    from farm_pipeline.segmentation.water import label_water_bodies

    w = np.asarray(water_mask, bool) & layers.valid
    if w.shape != layers.class_map.shape:
        raise InputError("water_mask", f"shape {w.shape} does not match the layers {layers.class_map.shape}")
    cls = layers.class_map.copy()
    cls[w] = CLASS_WATER
    fid = np.where(w, 0, layers.field_ids).astype(np.int32)
    tid = np.where(w, 0, layers.tree_region_ids).astype(np.int32)
    tid = _sequential(tid) if tid.any() else tid
    out = layers_from_rasters(cls, fid, tid, layers.pixel_size, params, valid=layers.valid,
                              water_ids=label_water_bodies(w))
    if len(layers.fields) and "region_id" in layers.fields.columns:
        reg = dict(zip(layers.fields["field_id"], layers.fields["region_id"]))
        out.fields["region_id"] = [reg.get(int(k), 0) for k in out.fields["field_id"]]
    return out


def with_built(layers: Layers, built: np.ndarray, building_ids: np.ndarray, params: LayerParams | None = None) -> Layers:
    """Lay the built-up layer (farmstead buildings and yards, an extension beyond the paper,
    from :func:`farm_pipeline.segmentation.buildings.detect_buildings`) over the field and
    background layers: those pixels get class ``CLASS_BUILT`` and lose their field id; tree
    and water pixels stay (a windbreak over a yard edge stays trees).  ``building_ids`` are
    kept on the built-up pixels only."""
    b = np.asarray(built, bool)
    bid = np.asarray(building_ids)
    if b.shape != layers.class_map.shape or bid.shape != b.shape:
        raise InputError("built", f"shape {b.shape} / {bid.shape} does not match the layers {layers.class_map.shape}")
    b = b & layers.valid
    b &= np.isin(layers.class_map, (CLASS_BACKGROUND, CLASS_FIELD))
    cls = layers.class_map.copy()
    cls[b] = CLASS_BUILT
    fid = np.where(b, 0, layers.field_ids).astype(np.int32)
    out = layers_from_rasters(cls, fid, layers.tree_region_ids, layers.pixel_size, params, valid=layers.valid,
                              water_ids=layers.water_ids, building_ids=np.where(b, bid, 0).astype(np.int32))
    if len(layers.fields) and "region_id" in layers.fields.columns:
        reg = dict(zip(layers.fields["field_id"], layers.fields["region_id"]))
        out.fields["region_id"] = [reg.get(int(k), 0) for k in out.fields["field_id"]]
    return out


def preview_regions(rgb: np.ndarray, labels: np.ndarray) -> np.ndarray:
    """Region masks over the image: random colours, red boundaries (Dagster preview)."""
    import cv2

    from farm_pipeline.viz import preview

    ov = preview.overlay(rgb, preview.colorize_labels(labels), 0.35)
    edge = cv2.morphologyEx(np.asarray(labels, np.float32), cv2.MORPH_GRADIENT, np.ones((3, 3))) > 0
    ov[edge] = (255, 0, 0)
    return ov


#: preview colours of the classes: background magenta, field yellow, tree green, water blue, built-up red
CLASS_COLOURS = np.array([[200, 0, 200], [255, 220, 0], [0, 190, 0], [0, 90, 255], [230, 40, 30]], np.uint8)


def preview_classes(rgb: np.ndarray, class_map: np.ndarray, field_ids: np.ndarray | None = None, valid=None) -> np.ndarray:
    """Class colours over the image, field outlines in red (Dagster preview)."""
    import cv2

    from farm_pipeline.viz import preview

    cm = np.clip(np.asarray(class_map), 0, len(CLASS_COLOURS) - 1)
    ov = preview.overlay(rgb, CLASS_COLOURS[cm], 0.45, mask=valid)
    if field_ids is not None:
        edge = cv2.morphologyEx(np.asarray(field_ids, np.float32), cv2.MORPH_GRADIENT, np.ones((3, 3))) > 0
        ov[edge] = (255, 0, 0)
    return ov


def preview_fields(rgb: np.ndarray, field_ids: np.ndarray, valid=None) -> np.ndarray:
    """Field instances over the image: each field a tint of its own colour, outlines in
    yellow (the Dagster preview of ``field_polygons``: one outline per field instance)."""
    import cv2

    from farm_pipeline.viz import preview

    ids = np.asarray(field_ids)
    n = int(ids.max(initial=0))
    lut = np.zeros((n + 1, 3), np.uint8)
    if n:
        # fixed colours per id (golden-ratio hues), independent of any random state
        h = (np.arange(1, n + 1) * 0.61803398875) % 1.0
        hsv = np.stack([h * 179, np.full(n, 200), np.full(n, 230)], 1).astype(np.uint8)[None]
        lut[1:] = cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)[0]
    mask = ids > 0 if valid is None else (ids > 0) & np.asarray(valid, bool)
    ov = preview.overlay(rgb, lut[ids], 0.35, mask=mask)
    edge = cv2.morphologyEx(ids.astype(np.float32), cv2.MORPH_GRADIENT, np.ones((3, 3))) > 0
    ov[edge] = (255, 255, 0)
    return ov


def to_geodataframes(layers: Layers, transform, crs, keep_in: tuple[float, float, float, float] | None = None):
    """Field and tree-region polygon tables as GeoDataFrames in CRS coordinates.

    Parameters
    ----------
    layers : Layers
    transform : affine.Affine
        Pixel-corner transform of the layer rasters.
    crs : CRS-like
    keep_in : (x0, y0, x1, y1), optional
        Tile core bounds: only polygons whose representative point lies inside are kept
        (each object belongs to exactly one tile).

    Returns
    -------
    (fields_gdf, tree_regions_gdf)
        Columns ``field_id, area_m2, region_id, geometry`` and
        ``region_id, kind, area_m2, width_m, length_m, geometry``.
    """
    import geopandas as gpd
    import shapely
    from shapely.affinity import affine_transform

    mat = [transform.a, transform.b, transform.d, transform.e, transform.c, transform.f]

    def conv(df):
        geoms = [affine_transform(g, mat) if g is not None else None for g in df["geometry"]]
        gdf = gpd.GeoDataFrame(df.drop(columns="geometry"), geometry=gpd.GeoSeries(geoms, crs=crs), crs=crs)
        if keep_in is not None and len(gdf):
            rp = shapely.point_on_surface(gdf.geometry.values)
            inside = Bounds(*keep_in).contains(shapely.get_x(rp), shapely.get_y(rp))
            gdf = gdf[inside].reset_index(drop=True)
        return gdf

    return conv(layers.fields), conv(layers.tree_regions)

"""Road vectors as an input (issue 21): GeoJSON, GeoPackage, GeoParquet or an OpenStreetMap extract.

A region may name a road vector file (``road_vectors:`` in its config,
:class:`farm_pipeline.core.config.RoadVectorsConfig`); :func:`read_road_vectors` reads it,
reprojects it to the tile's CRS, repairs or drops broken geometries, clips it to the tile +
halo and turns the OSM ``highway`` / ``surface`` / ``width`` / ``lanes`` tags (or the same
columns of any other format) into a road width and a surface class.  The road stage
(:func:`farm_pipeline.environment.roads.extract_road_network`) then trusts these lines and lets
the roads detected in the image fill only what they lack.

Why pyogrio (GDAL) and not pyosmium / pyrosm
--------------------------------------------
geopandas already reads GeoJSON, GeoPackage and (through pyarrow) GeoParquet here, and its
pyogrio engine bundles GDAL, whose ``OSM`` driver reads both ``.osm`` XML and ``.osm.pbf``
(``pyogrio.list_drivers()`` lists it) and assembles ways into LineStrings with their
``highway`` column and the other tags in an ``other_tags`` hstore string.  One maintained
reader for every format, no new dependency and no native build; pyosmium would add a second
C++ stack for one format, and pyrosm is unmaintained against current pandas/shapely.  The
GDAL OSM driver keeps the whole extract in a temporary database, which suits the extracts of
a region (a county is a few MB of ``.pbf``); a country-sized extract should be cut first
(``osmium extract``).

Every problem of the file is a clear outcome, never a crash later in the merge:

* another CRS: reprojected; no CRS: refused (:class:`~farm_pipeline.core.errors.InputError`
  naming the file) unless the region declares one (``road_vectors: {crs: ...}``; OSM is
  always WGS 84);
* invalid geometries: repaired with ``shapely.make_valid`` (their line parts kept), empty or
  non-line geometries dropped, with a warning;
* lines outside the tile + halo: clipped away (a warning when the whole file misses the
  tile);
* no roads at all (an OSM extract of buildings only): a warning, the tile keeps the roads
  detected from the image.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import geopandas as gpd
import numpy as np
import pandas as pd
import shapely
from shapely.geometry import LineString, box

from farm_pipeline.core.errors import InputError

__all__ = ["read_building_footprints", "read_road_vectors", "road_attributes", "SURFACES", "HIGHWAY_WIDTH_M", "surface_class",
           "parse_osm_tags"]

#: the road surface classes of the pipeline (edge column ``surface``)
SURFACES = ("paved", "gravel", "earth")

#: typical carriageway width (m) of each OSM ``highway`` class (used when no ``width`` / ``lanes`` tag)
HIGHWAY_WIDTH_M = {
    "motorway": 14.0, "trunk": 11.0, "primary": 9.0, "secondary": 7.5, "tertiary": 6.5,
    "unclassified": 5.5, "residential": 6.0, "living_street": 5.0, "service": 4.0, "road": 5.0,
    "track": 3.5, "motorway_link": 6.0, "trunk_link": 6.0, "primary_link": 6.0, "secondary_link": 5.5,
    "tertiary_link": 5.0, "busway": 6.0,
}
#: OSM highway classes that are roads a vehicle drives on (paths, footways, cycleways are not)
ROAD_HIGHWAYS = frozenset(HIGHWAY_WIDTH_M)
#: default surface of a highway class without a ``surface`` tag (tracks: earth, unless graded)
_HIGHWAY_SURFACE = {"track": "earth"}
_TRACKTYPE_SURFACE = {"grade1": "paved", "grade2": "gravel", "grade3": "gravel", "grade4": "earth",
                      "grade5": "earth"}
#: OSM ``surface`` values -> the three classes
_SURFACE_MAP = {
    **{v: "paved" for v in ("paved", "asphalt", "concrete", "concrete:plates", "concrete:lanes",
                            "paving_stones", "sett", "cobblestone", "chipseal", "metal", "wood", "bricks")},
    **{v: "gravel" for v in ("gravel", "fine_gravel", "compacted", "pebblestone", "unpaved", "rock",
                             "shells")},
    **{v: "earth" for v in ("dirt", "earth", "ground", "grass", "mud", "sand", "soil", "clay",
                            "grass_paver")},
}
_LANE_WIDTH_M = 3.25
_TAG_RE = re.compile(r'"((?:[^"\\]|\\.)*)"=>"((?:[^"\\]|\\.)*)"')


def parse_osm_tags(other_tags) -> dict[str, str]:
    """GDAL's OSM ``other_tags`` hstore string (``"k"=>"v","k2"=>"v2"``) as a dict."""
    if not isinstance(other_tags, str) or not other_tags:
        return {}
    return {k.replace('\\"', '"'): v.replace('\\"', '"') for k, v in _TAG_RE.findall(other_tags)}


def _number(v) -> float | None:
    """A tag value such as ``'5'``, ``'5.5 m'``, ``'3;4'`` as metres / count, else None."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return None
    if isinstance(v, (int, float, np.integer, np.floating)):
        f = float(v)
        return f if math.isfinite(f) and f > 0 else None
    m = re.match(r"\s*([0-9]+(?:[.,][0-9]+)?)\s*(m|ft|')?", str(v))
    if not m:
        return None
    f = float(m.group(1).replace(",", "."))
    if m.group(2) in ("ft", "'"):
        f *= 0.3048
    return f if f > 0 else None


def surface_class(surface) -> str | None:
    """An OSM-style ``surface`` value (or one of :data:`SURFACES`) as a surface class, else None."""
    if not isinstance(surface, str) or not surface.strip():
        return None
    s = surface.strip().lower().split(";")[0]
    return s if s in SURFACES else _SURFACE_MAP.get(s)


def road_attributes(highway=None, surface=None, width=None, lanes=None, tracktype=None,
                    default_width_m: float = 5.0) -> tuple[float, str | None, str]:
    """Width (m), surface class (None: unknown, left to the image) and where the width came from.

    Width: the ``width`` tag (clamped to 2-30 m), else ``lanes`` x 3.25 m (a one-lane road
    is at least 3.5 m), else the typical width of the ``highway`` class
    (:data:`HIGHWAY_WIDTH_M`), else ``default_width_m``.  Surface: the ``surface`` tag, else
    ``tracktype`` of a track, else ``earth`` for a ``track``, else unknown.
    """
    hw = highway.strip().lower() if isinstance(highway, str) else None
    w = _number(width)
    source = "width"
    if w is None:
        n = _number(lanes)
        if n is not None:
            w, source = max(3.5, round(n) * _LANE_WIDTH_M), "lanes"
    if w is None and hw in HIGHWAY_WIDTH_M:
        w, source = HIGHWAY_WIDTH_M[hw], "highway"
    if w is None:
        w, source = float(default_width_m), "default"
    w = float(min(max(w, 2.0), 30.0))
    s = surface_class(surface)
    if s is None and isinstance(tracktype, str):
        s = _TRACKTYPE_SURFACE.get(tracktype.strip().lower())
    if s is None and hw in _HIGHWAY_SURFACE:
        s = _HIGHWAY_SURFACE[hw]
    return w, s, source


def _is_osm(path: str) -> bool:
    p = path.lower()
    return p.endswith(".osm") or p.endswith(".osm.pbf") or p.endswith(".pbf")


def _is_parquet(path: str) -> bool:
    return path.lower().endswith((".parquet", ".geoparquet"))


def _file_crs(path: str, layer: str | None, what: str = "road vectors"):
    """CRS of the file (None when it has none); OSM is WGS 84."""
    import pyogrio

    if _is_osm(path):
        return "EPSG:4326"
    try:
        if _is_parquet(path):
            import pyarrow.parquet as pq

            meta = json.loads((pq.read_schema(path).metadata or {}).get(b"geo", b"{}"))
            col = meta.get("columns", {}).get(meta.get("primary_column", "geometry"), {})
            if "crs" not in col:  # GeoParquet: an absent crs means OGC:CRS84
                return "OGC:CRS84" if meta else None
            return None if col["crs"] is None else json.dumps(col["crs"])
        return pyogrio.read_info(path, layer=layer).get("crs")
    except Exception as exc:  # noqa: BLE001 - any reader failure is a bad input file
        raise InputError(path, f"cannot read the {what} ({exc.__class__.__name__}: {exc})") from None


def _read_any(path: str, layer: str | None, bbox=None, what: str = "road vectors"):
    """Read the file (only features meeting ``bbox``, in the file's CRS, where the format can
    filter: GDAL formats; a GeoParquet file is read whole)."""
    import pyogrio

    try:
        if _is_parquet(path):
            return gpd.read_parquet(path)
        lyr = layer or ("lines" if _is_osm(path) else None)
        return pyogrio.read_dataframe(path, layer=lyr, bbox=bbox, fid_as_index=True)
    except Exception as exc:  # noqa: BLE001 - any reader failure is a bad input file
        raise InputError(path, f"cannot read the {what} ({exc.__class__.__name__}: {exc})") from None


def _line_parts(g) -> list[LineString]:
    """LineString parts of a (repaired) geometry; polygons give their boundary rings (an OSM
    area highway is rare; a road drawn as a polygon keeps its outline as lines)."""
    if g is None or g.is_empty:
        return []
    out = []
    for p in shapely.get_parts(g):
        if p.geom_type == "LineString":
            if p.length > 0:
                out.append(p)
        elif p.geom_type == "LinearRing":
            out.append(LineString(p.coords))
        elif p.geom_type in ("MultiLineString", "GeometryCollection"):
            out.extend(_line_parts(p))
    return out


def read_road_vectors(path: str, *, crs, bounds=None, declared_crs=None, layer: str | None = None,
                      default_width_m: float = 5.0) -> tuple[gpd.GeoDataFrame, list[str]]:
    """Road centrelines of a vector file in ``crs``, clipped to ``bounds``, with width and surface.

    Parameters
    ----------
    path : str
        GeoJSON / GeoPackage / Shapefile (anything GDAL reads), GeoParquet (``.parquet``), or an
        OpenStreetMap ``.osm`` / ``.osm.pbf`` extract (its ``lines`` layer, ways with a road
        ``highway`` tag; footways, paths, cycleways, rail and waterways are not roads).
    crs
        The tile's CRS (anything ``pyproj`` accepts); ``None`` keeps the file's coordinates.
    bounds : (x0, y0, x1, y1), optional
        Tile + halo in ``crs``; lines are clipped to it.
    declared_crs : optional
        CRS of a file that has none (the region's ``road_vectors.crs``); a file with a CRS
        keeps its own.
    layer : str, optional
        Layer of a multi-layer file (GeoPackage; OSM default ``lines``).
    default_width_m : float
        Width of a road with no width, lanes or known highway class.

    Returns
    -------
    (GeoDataFrame, warnings)
        Columns ``vector_id`` (the feature id of the file: GDAL FID, OSM way id, GeoParquet row), ``highway``, ``width_m``, ``surface`` (one of
        :data:`SURFACES` or None when the file does not say), ``width_source``, geometry
        LineString; in file order, so the result is deterministic.

    Raises
    ------
    InputError
        The file is missing or unreadable, or has no CRS and none is declared.
    """
    path = str(path)
    name = Path(path).name
    if "://" not in path and not Path(path).is_file():
        raise InputError(path, "road vector file does not exist")
    warnings: list[str] = []
    src_crs = _file_crs(path, layer)
    if src_crs is None:
        src_crs = declared_crs
    if src_crs is None:
        raise InputError(path, "road vectors have no CRS: write one into the file or declare it in the region "
                               "config (road_vectors: {path: ..., crs: EPSG:...})")
    bbox = None
    if bounds is not None and crs is not None:  # read only what can reach the tile (spatial filter)
        from pyproj import CRS, Transformer

        tr = Transformer.from_crs(CRS.from_user_input(crs), CRS.from_user_input(src_crs), always_xy=True)
        x0, y0, x1, y1 = tr.transform_bounds(*bounds, densify_pts=21)
        pad = 0.01 * max(abs(x1 - x0), abs(y1 - y0))
        bbox = (x0 - pad, y0 - pad, x1 + pad, y1 + pad)
    df = _read_any(path, layer, bbox)
    if not isinstance(df, gpd.GeoDataFrame) or df.geometry is None:
        raise InputError(path, "has no geometry column")
    df = df.set_crs(src_crs, allow_override=True)
    fids = np.asarray(df.index, dtype=np.int64) if pd.api.types.is_integer_dtype(df.index) else np.arange(len(df))
    cols = {c.lower(): c for c in df.columns}
    tags = [parse_osm_tags(v) for v in df[cols["other_tags"]]] if "other_tags" in cols else [{}] * len(df)

    def col(key):
        if key in cols:
            return list(df[cols[key]])
        return [t.get(key) for t in tags]

    highway, surface, width, lanes, tracktype = (col(k) for k in ("highway", "surface", "width", "lanes",
                                                                  "tracktype"))
    keep = np.ones(len(df), bool)
    if _is_osm(path) or "highway" in cols:
        keep = np.array([isinstance(h, str) and h.strip().lower() in ROAD_HIGHWAYS
                         or (not _is_osm(path) and not isinstance(h, str)) for h in highway], bool)
        if _is_osm(path) and not keep.any():
            warnings.append(f"{name}: no roads in the OSM extract (no way with a road 'highway' tag"
                            f"{' near the tile' if bbox is not None else ''}); only the roads detected in the "
                            f"image are used")
    geoms = np.asarray(df.geometry.values, dtype=object)
    invalid = np.array([g is not None and not g.is_empty and not g.is_valid for g in geoms], bool)
    if invalid.any():
        geoms = geoms.copy()
        geoms[invalid] = shapely.make_valid(geoms[invalid])
        warnings.append(f"{name}: {int(invalid.sum())} invalid geometries repaired (shapely make_valid)")
    if crs is not None and df.crs is not None:
        gs = gpd.GeoSeries(geoms, crs=df.crs).to_crs(crs)
        geoms = np.asarray(gs.values, dtype=object)
    rows = []
    n_dropped = 0
    for i in np.flatnonzero(keep):
        parts = _line_parts(geoms[i])
        parts = [p for p in parts if np.isfinite(shapely.get_coordinates(p)).all()]
        if not parts:
            n_dropped += 1
            continue
        w, s, wsrc = road_attributes(highway[i], surface[i], width[i], lanes[i], tracktype[i], default_width_m)
        for p in parts:
            rows.append((int(fids[i]), highway[i] if isinstance(highway[i], str) else None, w, s, wsrc, p))
    if n_dropped:
        warnings.append(f"{name}: {n_dropped} empty, non-line or non-finite geometries dropped")
    if bbox is not None and len(df) == 0:
        warnings.append(f"{name}: every road line lies outside the tile and its halo "
                        f"({', '.join(f'{v:.0f}' for v in bounds)}); none used here")
    n_before = len(rows)
    if bounds is not None and rows:
        frame = box(*bounds)
        clipped = []
        for r in rows:
            c = r[-1].intersection(frame)
            for p in _line_parts(c):
                if p.length > 1e-6:
                    clipped.append(r[:-1] + (p,))
        if not clipped and n_before:
            warnings.append(f"{name}: all {n_before} road lines lie outside the tile and its halo "
                            f"({', '.join(f'{v:.0f}' for v in bounds)}); clipped away")
        rows = clipped
    out = gpd.GeoDataFrame(
        {"vector_id": pd.Series([r[0] for r in rows], dtype="int64"),
         "highway": pd.Series([r[1] for r in rows], dtype="object"),
         "width_m": pd.Series([r[2] for r in rows], dtype="float64"),
         "surface": pd.Series([r[3] for r in rows], dtype="object"),
         "width_source": pd.Series([r[4] for r in rows], dtype="object")},
        geometry=gpd.GeoSeries([r[5] for r in rows], crs=crs if crs is not None else df.crs),
        crs=crs if crs is not None else df.crs)
    return out, warnings


def read_building_footprints(path: str, *, crs, bounds=None, declared_crs=None,
                             layer: str | None = None) -> tuple[gpd.GeoDataFrame, list[str]]:
    """Building footprint polygons of a vector file in ``crs``, those meeting ``bounds``
    (issue 21 item 5; the region's ``building_vectors``).

    Same readers and CRS rules as :func:`read_road_vectors` (a file's own CRS wins; a file
    without one needs ``declared_crs``); invalid polygons are repaired (shapely make_valid),
    multi-polygons split into their parts, lines and points dropped with a warning.

    Returns
    -------
    (GeoDataFrame, warnings)
        Columns ``vector_id`` (the feature id), geometry Polygon; in file order.

    Raises
    ------
    InputError
        The file is missing or unreadable, has no CRS and none is declared, or holds no polygon.
    """
    path = str(path)
    name = Path(path).name
    what = "building footprints"
    if "://" not in path and not Path(path).is_file():
        raise InputError(path, "building footprint file does not exist")
    warnings: list[str] = []
    src_crs = _file_crs(path, layer, what) or declared_crs
    if src_crs is None:
        raise InputError(path, "building footprints have no CRS: write one into the file or declare it in the "
                               "region config (building_vectors: {path: ..., crs: EPSG:...})")
    bbox = None
    if bounds is not None and crs is not None:
        from pyproj import CRS, Transformer

        tr = Transformer.from_crs(CRS.from_user_input(crs), CRS.from_user_input(src_crs), always_xy=True)
        x0, y0, x1, y1 = tr.transform_bounds(*bounds, densify_pts=21)
        pad = 0.01 * max(abs(x1 - x0), abs(y1 - y0))
        bbox = (x0 - pad, y0 - pad, x1 + pad, y1 + pad)
    df = _read_any(path, layer, bbox, what)
    if not isinstance(df, gpd.GeoDataFrame) or df.geometry is None:
        raise InputError(path, "has no geometry column")
    df = df.set_crs(src_crs, allow_override=True)
    fids = np.asarray(df.index, dtype=np.int64) if pd.api.types.is_integer_dtype(df.index) else np.arange(len(df))
    geoms = np.asarray(df.geometry.values, dtype=object)
    invalid = np.array([g is not None and not g.is_empty and not g.is_valid for g in geoms], bool)
    if invalid.any():
        geoms = geoms.copy()
        geoms[invalid] = shapely.make_valid(geoms[invalid])
        warnings.append(f"{name}: {int(invalid.sum())} invalid footprints repaired (shapely make_valid)")
    if crs is not None:
        geoms = np.asarray(gpd.GeoSeries(geoms, crs=df.crs).to_crs(crs).values, dtype=object)
    ids, polys, n_other = [], [], 0
    for fid, g in zip(fids, geoms):
        if g is None or g.is_empty:
            continue
        parts = [q for q in shapely.get_parts(g) if q.geom_type == "Polygon" and q.area > 0]
        if not parts:
            n_other += 1
        for q in parts:
            if bounds is None or q.intersects(box(*bounds)):
                ids.append(int(fid))
                polys.append(q)
    if n_other:
        warnings.append(f"{name}: {n_other} features that are not polygons dropped (footprints must be polygons)")
    if len(df) and not polys and bounds is None:
        raise InputError(path, "holds no polygon: building footprints must be polygons")
    out = gpd.GeoDataFrame({"vector_id": np.asarray(ids, np.int64)}, geometry=gpd.GeoSeries(polys, crs=crs or df.crs),
                           crs=crs or df.crs)
    return out, warnings

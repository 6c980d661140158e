"""Tests of the synthetic farm generator (farm_pipeline.synth.farm).

Determinism is checked by writing a region twice and comparing file hashes (as
Infinigen does); truth consistency by re-deriving each raster truth from the vector
truth or from the image itself (structure tensor of the row texture).
"""

from __future__ import annotations

import hashlib
import math
import time

import cv2
import numpy as np
import pytest
import rasterio
import rasterio.features
import shapely
import yaml

from farm_pipeline.synth import farm as synth
from farm_pipeline.core.errors import ConfigError
from farm_pipeline.core.geo import world_to_pixel


@pytest.fixture(scope="module")
def scene() -> synth.SynthScene:
    return synth.generate_farm(seed=3, size_m=256.0, pixel_size=0.5)


def _angdiff(a, b):
    """Absolute difference of orientations mod pi, in [0, pi/2]."""
    d = np.mod(np.asarray(a) - np.asarray(b), np.pi)
    return np.minimum(d, np.pi - d)


def _gray(rgb):
    return rgb.astype(np.float32).mean(-1)


def _gradients(gray, mask=None):
    """Image gradients on a 2x (cubic) upsampled image with the Scharr operator.

    Rows 3-6 px apart are close to the Nyquist limit, where 3x3 derivative stencils at
    the native resolution are anisotropic; upsampling first keeps the estimate unbiased.
    """
    g2 = cv2.resize(gray, None, fx=2, fy=2, interpolation=cv2.INTER_CUBIC)
    gx = cv2.Scharr(g2, cv2.CV_32F, 1, 0)
    gy = cv2.Scharr(g2, cv2.CV_32F, 0, 1)
    if mask is None:
        return gx, gy, None
    m2 = cv2.resize(mask.astype(np.uint8), None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST) > 0
    return gx, gy, m2


def _structure_orientation(gray, mask):
    """Dominant row orientation (mod pi) of the texture inside ``mask`` (structure tensor)."""
    gx, gy, mask = _gradients(gray, mask)
    jxx, jyy, jxy = (gx * gx)[mask].sum(), (gy * gy)[mask].sum(), (gx * gy)[mask].sum()
    grad = 0.5 * math.atan2(2 * jxy, jxx - jyy)
    coherence = math.hypot(jxx - jyy, 2 * jxy) / max(jxx + jyy, 1e-9)
    return (grad + math.pi / 2) % math.pi, coherence


def _local_orientation(gray, sigma):
    """Per-pixel row orientation from a Gaussian-windowed structure tensor (sigma in px)."""
    gx, gy, _ = _gradients(gray)
    jxx = cv2.GaussianBlur(gx * gx, (0, 0), 2 * sigma)
    jyy = cv2.GaussianBlur(gy * gy, (0, 0), 2 * sigma)
    jxy = cv2.GaussianBlur(gx * gy, (0, 0), 2 * sigma)
    ang = np.mod(0.5 * np.arctan2(2 * jxy, jxx - jyy) + np.pi / 2, np.pi)
    return cv2.resize(ang, (gray.shape[1], gray.shape[0]), interpolation=cv2.INTER_NEAREST)


def _eroded(mask, px):
    return cv2.erode(mask.astype(np.uint8), np.ones((2 * px + 1, 2 * px + 1), np.uint8)).astype(bool)


def _near_trees(sc, metres=12.0):
    """Pixels within ``metres`` of a crown (cast shadows fall there)."""
    k = int(2 * metres / sc.pixel_size) + 1
    return cv2.dilate(sc.tree_canopy.astype(np.uint8), cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k))) > 0


# ----------------------------------------------------------------------------- API


def test_scene_arrays_and_tables(scene):
    H, W = scene.shape
    assert (H, W) == (512, 512)
    assert scene.rgb.shape == (H, W, 3) and scene.rgb.dtype == np.uint8
    assert scene.nir.shape == (H, W) and scene.nir.dtype == np.uint8
    assert scene.dem.dtype == np.float32 and scene.class_map.dtype == np.uint8
    assert scene.field_id_map.dtype == np.int32 and scene.row_angle.dtype == np.float32
    assert scene.transform.a == 0.5 and scene.transform.e == -0.5
    assert (scene.transform.c, scene.transform.f) == (500000.0, 4600000.0)
    assert scene.crs.to_epsg() == 32615
    assert set(np.unique(scene.class_map)) == {synth.CLASS_GRASS, synth.CLASS_FIELD, synth.CLASS_TREE,
                                               synth.CLASS_ROAD}
    f = scene.fields
    assert list(f.columns[:6]) == ["field_id", "crop", "row_kind", "row_angle", "row_spacing_m", "geometry"]
    assert set(f.crop) == set(synth.CROPS), "every crop type appears"
    assert set(f.row_kind) == set(synth.ROW_KINDS), "every row kind appears"
    assert (f.geom_type == "Polygon").all() and f.crs == scene.crs
    assert f.row_angle[f.row_kind == "straight"].notna().all()
    assert f.row_angle[f.row_kind != "straight"].isna().all()
    assert (f.row_spacing_m >= 3 * scene.pixel_size - 1e-9).all()
    assert set(scene.trees.kind) == {"cluster", "line"}
    assert set(scene.tree_regions.kind) == {"clustered", "linear"}
    assert scene.trees.crown_radius_m.between(2.0, 5.0).all()
    assert (scene.trees.height_m > scene.trees.crown_radius_m).all()
    assert sorted(scene.junctions.kind) == ["T", "T", "X"]
    assert scene.roads.width_m.between(4.0, 8.0).all()
    assert (scene.roads.geom_type == "LineString").all()
    assert sorted(scene.roads.kind) == ["curved", "straight", "straight", "straight"]


def test_georaster_views(scene):
    img = scene.image_raster()
    assert img.band_names == ("red", "green", "blue", "nir") and img.crs == scene.crs
    assert np.array_equal(img.rgb(), scene.rgb) and np.array_equal(img.band("nir"), scene.nir)
    assert img.pixel_size == scene.pixel_size
    b = img.bounds
    assert b == (500000.0, 4600000.0 - 256.0, 500256.0, 4600000.0)
    assert scene.dem_raster().data.shape == (1,) + scene.shape


def test_invalid_arguments_raise_config_error():
    with pytest.raises(ConfigError, match="size_m"):
        synth.generate_farm(size_m=50.0)
    with pytest.raises(ConfigError, match="pixel_size"):
        synth.generate_farm(size_m=256.0, pixel_size=0.0)
    with pytest.raises(ConfigError, match="projected"):
        synth.generate_farm(size_m=256.0, crs="EPSG:4326")
    with pytest.raises(ConfigError, match="seed"):
        synth.generate_farm(seed="x", size_m=256.0)
    with pytest.raises(ConfigError, match="name"):
        synth.write_synthetic_region("/tmp/never", name="Bad name", seed=0, size_m=128.0, pixel_size=1.0)
    with pytest.raises(ConfigError, match="image_compress"):
        synth.write_synthetic_region("/tmp/never", name="ok", seed=0, size_m=128.0, pixel_size=1.0,
                                     image_compress="png")


# ----------------------------------------------------------------------------- determinism


def _hashes(folder):
    return {p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def test_written_region_is_byte_identical_for_same_seed(tmp_path):
    a = tmp_path / "a"
    b = tmp_path / "b"
    c = tmp_path / "c"
    synth.write_synthetic_region(a, name="t", seed=11, size_m=160.0, pixel_size=1.0, tile_size_m=64, halo_m=8)
    synth.write_synthetic_region(b, name="t", seed=11, size_m=160.0, pixel_size=1.0, tile_size_m=64, halo_m=8)
    synth.write_synthetic_region(c, name="t", seed=12, size_m=160.0, pixel_size=1.0, tile_size_m=64, halo_m=8)
    ha, hb, hc = _hashes(a), _hashes(b), _hashes(c)
    expected = {"image.tif", "dem.tif", "region.yaml", "truth/class_map.tif", "truth/row_angle.tif",
                "truth/field_id.tif", "truth/vitality.tif", "truth/fields.parquet", "truth/trees.parquet",
                "truth/tree_regions.parquet", "truth/roads.parquet", "truth/junctions.parquet"}
    assert set(ha) == expected, "no stray temp files, every artifact present"
    assert ha == hb
    assert ha["image.tif"] != hc["image.tif"] and ha["truth/fields.parquet"] != hc["truth/fields.parquet"]


def test_written_files_read_back(tmp_path):
    import geopandas as gpd

    scene = synth.write_synthetic_region(tmp_path, name="r1", seed=5, size_m=128.0, pixel_size=1.0,
                                         tile_size_m=64, halo_m=8)
    cfg = yaml.safe_load((tmp_path / "region.yaml").read_text())
    assert cfg == {"name": "r1", "imagery": "image.tif", "elevation": "dem.tif", "tile_size_m": 64.0,
                   "halo_m": 8.0, "seed": 5}
    config = pytest.importorskip("farm_pipeline.core.config")
    rc = config.load_region(tmp_path / "region.yaml")
    assert rc.name == "r1" and rc.seed == 5 and rc.tile_size_m == 64.0
    assert rc.imagery_path == str((tmp_path / "image.tif").resolve())
    with rasterio.open(tmp_path / "image.tif") as src:
        assert src.count == 4 and src.crs == scene.crs and src.transform == scene.transform
        assert src.profile["tiled"] and src.compression.name.lower() == "deflate"
        img = src.read()
        assert src.descriptions == ("red", "green", "blue", "nir")
    assert np.array_equal(np.moveaxis(img[:3], 0, -1), scene.rgb) and np.array_equal(img[3], scene.nir)
    with rasterio.open(tmp_path / "truth" / "row_angle.tif") as src:
        ra = src.read(1)
    assert np.array_equal(np.isnan(ra), np.isnan(scene.row_angle))
    assert np.nanmax(np.abs(ra - scene.row_angle)) < 1e-3
    with rasterio.open(tmp_path / "truth" / "class_map.tif") as src:
        assert np.array_equal(src.read(1), scene.class_map)
    with rasterio.open(tmp_path / "dem.tif") as src:
        assert np.abs(src.read(1) - scene.dem).max() < 0.01
    fields = gpd.read_parquet(tmp_path / "truth" / "fields.parquet")
    assert fields.crs == scene.crs and len(fields) == len(scene.fields)
    assert np.allclose(fields.geometry.area, scene.fields.geometry.area)


# ----------------------------------------------------------------------------- truth consistency


def test_class_map_agrees_with_field_polygons(scene):
    H, W = scene.shape
    burned = rasterio.features.rasterize(
        [(g, int(i)) for g, i in zip(scene.fields.geometry, scene.fields.field_id)], out_shape=(H, W),
        transform=scene.transform, fill=0, dtype="int32")
    assert np.mean((burned > 0) != (scene.class_map == synth.CLASS_FIELD)) < 1e-3
    for fid in scene.fields.field_id:
        a, b = burned == fid, scene.field_id_map == fid
        iou = (a & b).sum() / max((a | b).sum(), 1)
        assert iou > 0.98, (fid, iou)
    # area of polygons vs pixel count
    px2 = scene.pixel_size ** 2
    counts = np.bincount(scene.field_id_map.ravel(), minlength=int(scene.fields.field_id.max()) + 1)
    for fid, g in zip(scene.fields.field_id, scene.fields.geometry):
        assert abs(counts[fid] * px2 - g.area) / g.area < 0.03


def test_fields_are_separated_by_margins(scene):
    # two different fields never touch: grass margins, roads or trees lie between them
    f = scene.field_id_map
    for a, b in ((f[:, :-1], f[:, 1:]), (f[:-1, :], f[1:, :])):
        touching = (a > 0) & (b > 0) & (a != b)
        assert not touching.any()
    assert (scene.class_map == synth.CLASS_GRASS).mean() > 0.03


def test_trees_inside_tree_regions_and_tree_pixels(scene):
    regions = scene.tree_regions
    inside = shapely.contains(shapely.union_all(regions.geometry.values), scene.trees.geometry.values)
    assert inside.all()
    # clustered trees lie in clustered regions, line trees in linear ones (whole crowns)
    for kind, rkind in (("cluster", "clustered"), ("line", "linear")):
        u = shapely.union_all(regions.geometry[regions.kind == rkind].values)
        crowns = shapely.buffer(scene.trees.geometry[scene.trees.kind == kind].values,
                                scene.trees.crown_radius_m[scene.trees.kind == kind].values - 0.15)
        assert shapely.within(crowns, u.buffer(0.01)).all(), kind
    cols, rows = world_to_pixel(scene.transform, scene.trees.geometry.x, scene.trees.geometry.y)
    assert (scene.class_map[rows.astype(int), cols.astype(int)] == synth.CLASS_TREE).all()
    # crown pixels are tree pixels; tree pixels are darker than field pixels on average
    assert np.mean(scene.class_map[scene.tree_canopy] == synth.CLASS_TREE) > 0.99
    g = _gray(scene.rgb)
    assert g[scene.tree_canopy].mean() < g[scene.class_map == synth.CLASS_FIELD].mean() - 20
    # woodlots have gaps (part of a clustered region is not under a crown)
    cl = rasterio.features.rasterize(regions.geometry[regions.kind == "clustered"], out_shape=scene.shape,
                                     transform=scene.transform).astype(bool)
    frac = scene.tree_canopy[cl].mean()
    assert 0.3 < frac < 0.9, frac


def test_tree_line_spacing(scene):
    line = scene.trees[scene.trees.kind == "line"]
    xy = np.c_[line.geometry.x, line.geometry.y]
    d = np.sqrt(((xy[:, None] - xy[None]) ** 2).sum(-1))
    np.fill_diagonal(d, np.inf)
    nn = d.min(1)
    assert 5.0 < np.median(nn) < 11.0, np.median(nn)  # spacing h = 6-10 m with jitter


def test_roads_within_road_pixels(scene):
    H, W = scene.shape
    for g, w in zip(scene.roads.geometry, scene.roads.width_m):
        pts = [g.interpolate(s) for s in np.arange(0.0, g.length, 1.0)]
        x = np.array([p.x for p in pts])
        y = np.array([p.y for p in pts])
        c, r = world_to_pixel(scene.transform, x, y)
        ok = (c >= 0) & (c < W) & (r >= 0) & (r < H)
        assert (scene.class_map[r[ok].astype(int), c[ok].astype(int)] == synth.CLASS_ROAD).all()
        # the road pixels around this centreline span its width (+- 1 px)
        band = rasterio.features.rasterize([g.buffer(w / 2 - scene.pixel_size)], out_shape=(H, W),
                                           transform=scene.transform).astype(bool)
        assert np.mean(scene.class_map[band] == synth.CLASS_ROAD) > 0.995
    outer = rasterio.features.rasterize(
        [g.buffer(w / 2 + scene.pixel_size) for g, w in zip(scene.roads.geometry, scene.roads.width_m)],
        out_shape=(H, W), transform=scene.transform).astype(bool)
    assert not (scene.class_map == synth.CLASS_ROAD)[~outer].any()
    # road pixels look grey (low saturation)
    hsv = cv2.cvtColor(scene.rgb, cv2.COLOR_RGB2HSV)
    core = scene.class_map == synth.CLASS_ROAD
    assert np.median(hsv[..., 1][core]) < np.median(hsv[..., 1][scene.class_map == synth.CLASS_FIELD])


def test_junctions_lie_on_roads(scene):
    lines = scene.roads.geometry.values

    def end_distance(l, p):
        return min(shapely.distance(shapely.points(l.coords[0]), p), shapely.distance(shapely.points(l.coords[-1]), p))

    for kind, p in zip(scene.junctions.kind, scene.junctions.geometry):
        d = shapely.distance(lines, p)
        assert (d < 1e-6).sum() >= 2, kind
        ends = [end_distance(l, p) for l in lines[d < 1e-6]]
        if kind == "T":  # one road ends at a T junction
            assert min(ends) < 1e-6
        else:  # both roads run through an X junction
            assert min(ends) > 10.0

    def bulge(g):  # largest distance of the centreline from its chord, relative to the chord
        chord = shapely.linestrings([g.coords[0], g.coords[-1]])
        return max(shapely.distance(shapely.points(c), chord) for c in g.coords) / chord.length

    b = sorted(bulge(g) for g in lines)
    assert b[-1] > 0.025 and b[0] < 1e-9  # one curved road, straight ones


def test_row_angle_nan_outside_fields(scene):
    inside = scene.field_id_map > 0
    assert np.isnan(scene.row_angle[~inside]).all()
    ra = scene.row_angle[inside]
    assert np.isfinite(ra).all() and (ra >= 0).all() and (ra < np.pi + 1e-6).all()
    for fid, kind, th in zip(scene.fields.field_id, scene.fields.row_kind, scene.fields.row_angle):
        if kind == "straight":
            assert np.allclose(scene.row_angle[scene.field_id_map == fid], th, atol=1e-5)


def test_straight_rows_match_texture_orientation(scene):
    gray = _gray(scene.rgb)
    near_trees = _near_trees(scene)
    checked = 0
    for fid, crop, kind, th in zip(scene.fields.field_id, scene.fields.crop, scene.fields.row_kind,
                                   scene.fields.row_angle):
        if kind != "straight" or crop == "bare_soil":
            continue
        m = _eroded(scene.field_id_map == fid, 3) & ~near_trees
        if m.sum() < 2000:
            continue
        est, coh = _structure_orientation(gray, m)
        assert _angdiff(est, th) < math.radians(3.0), (fid, crop, math.degrees(est), math.degrees(th), coh)
        checked += 1
    assert checked >= 2


def test_curved_rows_match_local_texture_orientation():
    # a scene with more curved fields, checked pixel-wise with a local structure tensor
    sc = synth.generate_farm(seed=1, size_m=256.0, pixel_size=0.5)
    est = _local_orientation(_gray(sc.rgb), 3.0)
    near_trees = _near_trees(sc)
    checked = 0
    for fid, crop, kind in zip(sc.fields.field_id, sc.fields.crop, sc.fields.row_kind):
        if kind == "straight" or crop not in synth.LIVING_CROPS:
            continue
        m = _eroded(sc.field_id_map == fid, 6) & ~near_trees
        if m.sum() < 1500:
            continue
        err = _angdiff(est[m], sc.row_angle[m])
        assert np.median(err) < math.radians(10.0), (fid, crop, kind, np.degrees(np.median(err)))
        checked += 1
    assert checked >= 1


def test_row_spacing_matches_texture_period(scene):
    # the dominant frequency across straight rows equals 1 / row_spacing
    gray = _gray(scene.rgb)
    tested = 0
    for fid, crop, kind, th, s in zip(scene.fields.field_id, scene.fields.crop, scene.fields.row_kind,
                                      scene.fields.row_angle, scene.fields.row_spacing_m):
        if kind != "straight" or crop not in synth.LIVING_CROPS:
            continue
        m = _eroded(scene.field_id_map == fid, 3)
        rr, cc = np.nonzero(m)
        if rr.size < 2000:
            continue
        phi = (-(cc + 0.5) * math.sin(th) + (rr + 0.5) * math.cos(th)) * scene.pixel_size
        v = gray[rr, cc] - gray[rr, cc].mean()
        freqs = np.linspace(1 / 8.0, 1 / 1.2, 400)
        power = [abs(np.sum(v * np.exp(-2j * np.pi * f * phi))) for f in freqs]
        f_best = freqs[int(np.argmax(power))]
        assert abs(1 / f_best - s) / s < 0.05, (fid, 1 / f_best, s)
        tested += 1
    assert tested >= 1


def test_vitality_truth(scene):
    v = scene.vitality
    assert v.dtype == np.float32 and v.min() >= 0.0 and v.max() <= 1.0
    living = scene.fields.field_id[scene.fields.crop.isin(synth.LIVING_CROPS)].values
    lm = np.isin(scene.field_id_map, living)
    assert (v[~lm] == 0).all()
    rgb = scene.rgb.astype(np.float32)
    ndvi = (scene.nir.astype(np.float32) - rgb[..., 0]) / (scene.nir + rgb[..., 0] + 1.0)
    ndvi_s = cv2.blur(ndvi, (9, 9))  # smoothed over the row period
    for fid in living:
        m = _eroded(scene.field_id_map == fid, 5)
        if m.sum() < 1000:
            continue
        assert v[m].std() > 0.03, "healthier / weaker patches inside a field"
        corr = np.corrcoef(v[m], ndvi_s[m])[0, 1]
        assert corr > 0.3, (fid, corr)  # greener / more NIR where vitality is high


def test_dem_is_smooth_with_relief(scene):
    dem = scene.dem.astype(np.float64)
    relief = dem.max() - dem.min()
    assert 5.0 < relief < 40.0  # 20-40 m over the full extent; a 256 m scene sees part of it
    gr, gc = np.gradient(dem, scene.pixel_size)
    assert np.hypot(gr, gc).max() < 1.0
    lap = np.abs(dem[2:, 1:-1] + dem[:-2, 1:-1] + dem[1:-1, 2:] + dem[1:-1, :-2] - 4 * dem[1:-1, 1:-1])
    assert lap.max() < 0.1  # no pixel-scale noise
    hp = dem - cv2.GaussianBlur(dem, (0, 0), 2.0)
    assert np.abs(hp[8:-8, 8:-8]).max() < 0.1


def test_image_looks_like_farmland_not_noise(scene):
    rgb = scene.rgb.astype(np.float32)
    g = rgb.mean(-1)
    means = {c: rgb[scene.class_map == c].mean(0) for c in range(4)}
    assert means[synth.CLASS_TREE].mean() < means[synth.CLASS_GRASS].mean()
    assert means[synth.CLASS_GRASS][1] > means[synth.CLASS_GRASS][2]  # grass is green, not blue
    # living crops are greener than bare soil
    f = scene.fields
    exg = 2 * rgb[..., 1] - rgb[..., 0] - rgb[..., 2]
    live = np.isin(scene.field_id_map, f.field_id[f.crop.isin(["soybean", "corn", "sugarcane"])].values)
    bare = np.isin(scene.field_id_map, f.field_id[f.crop == "bare_soil"].values)
    assert exg[live].mean() > exg[bare].mean() + 15
    # spatial structure: neighbouring pixels are strongly correlated (not white noise)
    a, b = g[:, :-1].ravel(), g[:, 1:].ravel()
    assert np.corrcoef(a, b)[0, 1] > 0.8
    # regions are distinguishable: between-field variance of the mean colour is a large
    # part of the total variance of field pixels
    ids = scene.field_id_map[scene.field_id_map > 0]
    gv = g[scene.field_id_map > 0]
    mean_per = np.bincount(ids, gv) / np.maximum(np.bincount(ids), 1)
    assert np.var(mean_per[ids]) / np.var(gv) > 0.3


def test_other_pixel_sizes_and_seeds():
    sc = synth.generate_farm(seed=9, size_m=200.0, pixel_size=1.0, crs="EPSG:32633", origin=(400000.0, 5500000.0))
    assert sc.shape == (200, 200)
    assert sc.crs.to_epsg() == 32633
    assert (sc.fields.row_spacing_m >= 3.0).all()
    b = sc.fields.total_bounds
    assert b[0] >= 400000.0 and b[2] <= 400200.0 and b[1] >= 5499800.0 and b[3] <= 5500000.0
    cols, rows = world_to_pixel(sc.transform, sc.trees.geometry.x, sc.trees.geometry.y)
    assert (sc.class_map[rows.astype(int), cols.astype(int)] == synth.CLASS_TREE).all()


@pytest.mark.slow
def test_full_size_scene_is_fast():
    t0 = time.perf_counter()
    sc = synth.generate_farm(seed=7, size_m=1024.0, pixel_size=0.5)
    dt = time.perf_counter() - t0
    assert sc.shape == (2048, 2048)
    assert dt < 20.0, dt

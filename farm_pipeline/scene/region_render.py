"""The region render: the per-tile ``topdown_render`` GeoTIFFs mosaicked as one GDAL VRT, and
the colour step across tile seams measured on it (issue 16, point 8 and benchmark
``render_seam_step``).

The VRT is written by hand (neither ``gdalbuildvrt`` nor the ``osgeo`` bindings are part of
the environment; rasterio reads VRTs but does not build them): one ``SimpleSource`` per tile
and band taking the tile's *core* window only (each GeoTIFF covers tile + halo, the halo is
the neighbour's), and a dataset ``MaskBand`` from each tile's internal mask, so a tile not
rendered yet is a hole (mask 0), never black ground. Source paths are relative to the VRT
(``relativeToVRT="1"``), so the artifact folder can be moved.

**Seams**: a plant or tree belongs to the one tile whose core holds its anchor, but its
canopy reaches over the seam into the neighbour's core, which the neighbour's render does not
draw. Each tile therefore also writes its *overhang* (``render_overhang/<key>.tif``: tile +
halo, mask = the halo pixels covered by the tile's own objects,
:func:`farm_pipeline.scene.render.overhang_mask`); after all cores, the VRT lays each overhang
over the neighbours with ``ComplexSource`` / ``UseMaskBand`` (only the covered pixels are
written), so a canopy that crosses a seam is drawn whole and the same pixel gets the same
colour as in the tile that owns it. Where two canopies overlap there, the overhanging one is on top (no depth test
across tiles: both are plant canopy). Any GDAL reader (rasterio,
QGIS, ``gdal_translate region.vrt region.tif``) opens it; nothing is copied, so the region
render costs a header read per tile.

``seam_step`` reads thin windows of the VRT along every interior seam (never the whole
mosaic): the mean absolute colour difference of the pixel pairs straddling a seam, against
the same statistic for pixel pairs ``away_m`` to either side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from xml.sax.saxutils import escape

import numpy as np
from affine import Affine

from farm_pipeline.core.errors import InputError

__all__ = ["RenderTile", "vrt_xml", "seam_step", "seams_px", "OVERHANG_FOLDER"]

#: folder of the tiles' render overhangs in the artifact store (``<key>.tif``, a sidecar of
#: ``topdown_render``, read here)
OVERHANG_FOLDER = "render_overhang"


@dataclass(frozen=True)
class RenderTile:
    """One tile's render: path relative to the VRT, core bounds, and the GeoTIFF header."""

    rel_path: str
    core_bounds: tuple[float, float, float, float]
    transform: Affine
    width: int
    height: int
    block: tuple[int, int] = (256, 256)  # (x, y) block size of the GeoTIFF (the COG writer's is 512)
    #: the tile's render overhang (its own instances reaching over its core into the halo; its
    #: mask is those pixels): ``(rel_path, transform, width, height, block)``, or None
    overhang: tuple | None = None


def _window(transform: Affine, bounds, what: str):
    """``(col_off, row_off, w, h)`` of ``bounds`` on a north-up pixel grid (exact to 1e-3 px)."""
    x0, y0, x1, y1 = bounds
    inv = ~transform
    c0, r0 = inv * (x0, y1)
    c1, r1 = inv * (x1, y0)
    out = []
    for v in (c0, r0, c1 - c0, r1 - r0):
        iv = round(v)
        if abs(v - iv) > 1e-3:
            raise InputError(what, f"tile core {tuple(bounds)} is not on the region's pixel grid")
        out.append(int(iv))
    return tuple(out)


def vrt_xml(tiles: list[RenderTile], crs_wkt: str, *, bands=("red", "green", "blue")) -> tuple[str, dict]:
    """The VRT document mosaicking the tiles' cores, and its grid (``width, height, transform``).

    All tiles must share one north-up pixel size (they do: one region's grid).
    """
    if not tiles:
        raise InputError("topdown_render", "no tile render to mosaic")
    px = tiles[0].transform.a
    py = tiles[0].transform.e
    if tiles[0].transform.b or tiles[0].transform.d or py >= 0:
        raise InputError(tiles[0].rel_path, "render is not north-up")
    for t in tiles:
        if not (math.isclose(t.transform.a, px) and math.isclose(t.transform.e, py)):
            raise InputError(t.rel_path, "pixel size differs from the other tiles of the region")
    from farm_pipeline.core.seams import check_disjoint

    check_disjoint([(t.rel_path, t.core_bounds) for t in tiles], "tile cores")
    x0 = min(t.core_bounds[0] for t in tiles)
    y1 = max(t.core_bounds[3] for t in tiles)
    x1 = max(t.core_bounds[2] for t in tiles)
    y0 = min(t.core_bounds[1] for t in tiles)
    gt = Affine(px, 0.0, x0, 0.0, py, y1)
    width, height = round((x1 - x0) / px), round((y1 - y0) / -py)
    sources, rings = [], []
    for t in sorted(tiles, key=lambda t: t.rel_path):
        sc, sr, sw, sh = _window(t.transform, t.core_bounds, t.rel_path)
        dc, dr, dw, dh = _window(gt, t.core_bounds, t.rel_path)
        if sc < 0 or sr < 0 or sc + sw > t.width or sr + sh > t.height:
            raise InputError(t.rel_path, "render does not cover the tile core")
        sources.append((escape(t.rel_path), t.width, t.height, (sc, sr, sw, sh), (dc, dr, dw, dh), t.block))
        if t.overhang is not None:  # laid over the neighbours' cores after all cores, by its mask
            opath, otr, ow, oh, oblock = t.overhang
            if not (math.isclose(otr.a, px) and math.isclose(otr.e, py)):
                raise InputError(opath, "overhang pixel size differs from the tile render's")
            oc, orow = (round(v) for v in (~gt) * (otr.c, otr.f))
            c0, r0 = max(0, -oc), max(0, -orow)
            c1, r1 = min(ow, width - oc), min(oh, height - orow)
            if c1 > c0 and r1 > r0:
                rings.append((escape(opath), ow, oh, (c0, r0, c1 - c0, r1 - r0),
                              (c0 + oc, r0 + orow, c1 - c0, r1 - r0), oblock))

    def src(band: str, s, kind: str = "SimpleSource") -> str:
        path, w, h, (sc, sr, sw, sh), (dc, dr, dw, dh), (bx, by) = s
        return (f'    <{kind}>\n'
                f'      <SourceFilename relativeToVRT="1">{path}</SourceFilename>\n'
                f'      <SourceBand>{band}</SourceBand>\n'
                f'      <SourceProperties RasterXSize="{w}" RasterYSize="{h}" DataType="Byte" '
                f'BlockXSize="{bx}" BlockYSize="{by}"/>\n'
                f'      <SrcRect xOff="{sc}" yOff="{sr}" xSize="{sw}" ySize="{sh}"/>\n'
                f'      <DstRect xOff="{dc}" yOff="{dr}" xSize="{dw}" ySize="{dh}"/>\n'
                + ('      <UseMaskBand>true</UseMaskBand>\n' if kind == "ComplexSource" else '')
                + f'    </{kind}>\n')

    out = [f'<VRTDataset rasterXSize="{width}" rasterYSize="{height}">\n',
           f'  <SRS>{escape(crs_wkt)}</SRS>\n',
           f'  <GeoTransform>{gt.c!r}, {gt.a!r}, 0.0, {gt.f!r}, 0.0, {gt.e!r}</GeoTransform>\n']
    for i, name in enumerate(bands, start=1):
        out.append(f'  <VRTRasterBand dataType="Byte" band="{i}">\n    <Description>{escape(name)}</Description>\n')
        out.extend(src(str(i), s) for s in sources)
        # overhang of each tile's own objects into its neighbours' cores, over them (module docstring)
        out.extend(src(str(i), s, "ComplexSource") for s in rings)
        out.append('  </VRTRasterBand>\n')
    out.append('  <MaskBand>\n    <VRTRasterBand dataType="Byte">\n')
    out.extend(src("mask,1", s) for s in sources)
    out.append('    </VRTRasterBand>\n  </MaskBand>\n</VRTDataset>\n')
    return "".join(out), {"width": width, "height": height, "transform": tuple(gt)[:6]}


def _pairs(ds, seam_px: int, along: tuple[int, int], vertical: bool, offsets: list[int]):
    """Sum / count of |a - b| over the pixel pairs (seam_px + o - 1, seam_px + o) for each offset."""
    from rasterio.windows import Window

    a0, a1 = along
    sums, counts = [], []
    for o in offsets:
        c = seam_px + o
        if vertical:
            if c - 1 < 0 or c >= ds.width:
                sums.append(0.0), counts.append(0)
                continue
            win = Window(c - 1, a0, 2, a1 - a0)
        else:
            if c - 1 < 0 or c >= ds.height:
                sums.append(0.0), counts.append(0)
                continue
            win = Window(a0, c - 1, a1 - a0, 2)
        data = ds.read(window=win).astype(np.int16)
        mask = ds.read_masks(1, window=win) > 0
        if vertical:
            d = np.abs(data[:, :, 1] - data[:, :, 0])
            ok = mask[:, 1] & mask[:, 0]
        else:
            d = np.abs(data[:, 1, :] - data[:, 0, :])
            ok = mask[1, :] & mask[0, :]
        sums.append(float(d[:, ok].sum()))
        counts.append(int(ok.sum()) * data.shape[0])
    return sums, counts


def seam_step(vrt_path, seams_px: list[tuple[str, int, int, int]], away_px: int) -> dict:
    """Mean absolute colour step across the seams and ``away_px`` to either side of them.

    ``seams_px``: ``("v", col, row0, row1)`` for a vertical seam between columns ``col - 1`` and
    ``col`` over rows ``[row0, row1)``; ``("h", row, col0, col1)`` likewise. Returns
    ``render_seam_step``, ``render_away_step`` (both in 0..255 units, averaged over bands and
    pixel pairs where both pixels are valid) and their ratio ``render_seam_ratio``.
    """
    import rasterio

    s_sum = s_n = a_sum = a_n = 0.0
    with rasterio.open(str(vrt_path)) as ds:
        for kind, at, lo, hi in seams_px:
            sums, counts = _pairs(ds, at, (lo, hi), kind == "v", [0, -away_px, away_px])
            s_sum += sums[0]
            s_n += counts[0]
            a_sum += sums[1] + sums[2]
            a_n += counts[1] + counts[2]
    seam = s_sum / s_n if s_n else None
    away = a_sum / a_n if a_n else None
    return {"render_seam_step": None if seam is None else round(seam, 4),
            "render_away_step": None if away is None else round(away, 4),
            "render_seam_ratio": (round(seam / away, 4) if seam is not None and away else None),
            "seam_pairs": int(s_n)}


def seams_px(core_bounds: list, grid: dict) -> list[tuple[str, int, int, int]]:
    """The interior seams of the tile cores (:func:`farm_pipeline.core.seams.seam_segments`) in
    pixels of the VRT grid ``grid`` (from :func:`vrt_xml`), for :func:`seam_step`."""
    from farm_pipeline.core.seams import seam_segments

    gt = Affine(*grid["transform"])
    inv = ~gt
    out = []
    for kind, at, lo, hi in seam_segments(core_bounds):
        if kind == "v":
            c, r_a = inv * (at, hi)
            _, r_b = inv * (at, lo)
            out.append(("v", round(c), round(min(r_a, r_b)), round(max(r_a, r_b))))
        else:
            c_a, r = inv * (lo, at)
            c_b, _ = inv * (hi, at)
            out.append(("h", round(r), round(min(c_a, c_b)), round(max(c_a, c_b))))
    return out

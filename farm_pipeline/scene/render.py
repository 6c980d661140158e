"""Orthographic top-down rendering of tile scenes, headless on CPU (issue 6, paper sec. 8.1).

The paper compares bird's-eye renderings of the generated scene with the input satellite
image (sec. 8.1, PSNR / MS-SSIM).  :func:`render_topdown` draws a tile's binary glTF
(as written by :func:`farm_pipeline.scene.build.build_tile_scene`) from straight above with an
orthographic camera whose footprint is exactly the requested bounds at the requested
pixel grid, so the result aligns pixel for pixel with the imagery tile.

What is drawn comes from the scene only: the terrain with its ground texture (the grass
layer, soil under fields), road ribbons, and every plant and tree as a GPU instance of its
procedural model (``EXT_mesh_gpu_instancing``: translation, quaternion rotation, scale).
The input image is never pasted onto fields or trees.

Backend: moderngl with a headless EGL context (Mesa llvmpipe on CPU).  It was chosen over
open3d 0.19's OffscreenRenderer by measurement: open3d has no instancing, so the plants
must be expanded into one mesh first.  On a 256 m synthetic tile (40,718 instances,
8.5 M triangles, 1024^2 px, 2 shared cores): open3d 13.8 s to expand + 11.2 s to render;
moderngl 1.3 s drawing the same instanced geometry, 0.34 s with impostors.  A 512 m tile
with 1.4 M plants takes ~3.5 s with impostors (benchmarks/scene.py).

Shading: linear-space Lambert lighting normalised so that flat, upward-facing ground keeps
exactly its texture colour (``k = ambient + (1 - ambient) * max(n.l, 0) / l_y``), vertex and
texture colours handled in linear space, output in sRGB, ``supersample`` x supersampling
with an area filter.
"""

from __future__ import annotations

import os

import numpy as np

from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.io.gltf import instance_trs, node_offset_scale
from farm_pipeline.scene.build import TileScene, accessor_array, read_glb

__all__ = ["render_topdown", "perspective_view", "SceneBuffers", "scene_buffers", "overhang_mask"]

_VS_MESH = """
#version 330
uniform mat4 mvp;
in vec3 in_pos; in vec3 in_nrm; in vec4 in_col; in vec2 in_uv;
out vec3 v_nrm; out vec4 v_col; out vec2 v_uv;
void main() {
    gl_Position = mvp * vec4(in_pos, 1.0);
    v_nrm = in_nrm; v_col = in_col; v_uv = in_uv;
}
"""

_VS_INST = """
#version 330
uniform mat4 mvp;
in vec3 in_pos; in vec3 in_nrm; in vec4 in_col;
in vec3 i_t; in vec4 i_q; in vec3 i_s; in vec3 i_c;
out vec3 v_nrm; out vec4 v_col; out vec2 v_uv;
vec3 qrot(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
void main() {
    vec3 p = qrot(i_q, in_pos * i_s) + i_t;
    gl_Position = mvp * vec4(p, 1.0);
    v_nrm = qrot(i_q, in_nrm / i_s); v_col = vec4(in_col.rgb * i_c, in_col.a); v_uv = vec2(0.0);
}
"""

_VS_IMP = """
#version 330
uniform mat4 mvp;
in vec3 in_pos; in vec2 in_uv;
in vec3 i_t; in vec4 i_q; in vec3 i_s;
out vec2 v_uv;
flat out int v_id;
vec3 qrot(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
void main() {
    gl_Position = mvp * vec4(qrot(i_q, in_pos * i_s) + i_t, 1.0);
    v_uv = in_uv;
    v_id = gl_InstanceID;
}
"""

_FS_IMP = """
#version 330
uniform sampler2D tex;
in vec2 v_uv;
flat in int v_id;
out vec4 f_col;
uint hash(uint x) { x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16; return x; }
void main() {
    vec4 c = texture(tex, v_uv);
    // stochastic transparency: the coverage becomes the share of (super)samples kept,
    // independently per instance so overlapping plants combine as 1 - prod(1 - a)
    uvec2 p = uvec2(gl_FragCoord.xy);
    uint hsh = hash(p.x * 73856093u ^ p.y * 19349663u ^ hash(uint(v_id)));
    if (c.a <= (float(hsh & 65535u) + 0.5) / 65536.0) discard;
    f_col = vec4(c.rgb / max(c.a, 1e-4), 1.0);
}
"""

_FS = """
#version 330
uniform sampler2D tex;
uniform int use_tex;
uniform vec3 light;
uniform float ambient;
in vec3 v_nrm; in vec4 v_col; in vec2 v_uv;
out vec4 f_col;
void main() {
    vec3 base = v_col.rgb;
    if (use_tex == 1) { base = pow(texture(tex, v_uv).rgb, vec3(2.2)); }
    vec3 n = normalize(v_nrm);
    if (!gl_FrontFacing) { n = -n; }
    float k = ambient + (1.0 - ambient) * max(dot(n, light), 0.0) / light.y;
    f_col = vec4(pow(clamp(base * k, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
"""


class SceneBuffers:
    """Arrays of a tile glb needed to draw it (parsed once, reusable).

    Attributes
    ----------
    meshes : list of dict
        ``positions, normals, colors (float RGBA linear), uv, indices, texture (H,W,3 uint8 or None)``
        and ``instances`` (None or dict of ``t, q, s`` arrays) per drawn node.
    origin : tuple
        Local frame origin ``(ox, oy, oz)`` in CRS coordinates.
    bounds : tuple
        Tile core bounds in CRS coordinates.
    """

    def __init__(self, meshes, origin, bounds):
        self.meshes = meshes
        self.origin = origin
        self.bounds = bounds


def scene_buffers(scene) -> SceneBuffers:
    """Parse a tile glb (bytes or :class:`TileScene`) into :class:`SceneBuffers`."""
    import cv2

    data = scene.glb if isinstance(scene, TileScene) else scene
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise InputError("tile_scene", f"expected glb bytes or a TileScene, got {type(scene).__name__}")
    doc, binv = read_glb(bytes(data))
    root = doc["nodes"][doc["scenes"][doc.get("scene", 0)]["nodes"][0]]
    meta = root.get("extras", {}).get("farm_scene")
    if meta is None:
        raise InputError("tile_scene", "glb has no extras.farm_scene (not written by farm_pipeline.scene.build)")
    images = {}
    out = []
    mesh_cache: dict[int, list] = {}

    def prim_arrays(mi):
        if mi in mesh_cache:
            return mesh_cache[mi]
        prims = []
        for p in doc["meshes"][mi]["primitives"]:
            at = p["attributes"]
            d = {"positions": accessor_array(doc, binv, at["POSITION"]),
                 "normals": accessor_array(doc, binv, at["NORMAL"]),
                 "indices": accessor_array(doc, binv, p["indices"]).reshape(-1).astype(np.uint32)}
            n = len(d["positions"])
            d["colors"] = accessor_array(doc, binv, at["COLOR_0"]) if "COLOR_0" in at else np.ones((n, 4), np.float32)
            if d["colors"].shape[1] == 3:
                d["colors"] = np.column_stack([d["colors"], np.ones(n, np.float32)])
            d["uv"] = accessor_array(doc, binv, at["TEXCOORD_0"]) if "TEXCOORD_0" in at else np.zeros((n, 2), np.float32)
            mat = doc["materials"][p["material"]] if "material" in p else {}
            bct = mat.get("pbrMetallicRoughness", {}).get("baseColorTexture")
            d["texture"] = None
            if bct is not None:
                src = doc["textures"][bct["index"]]["source"]
                if src not in images:
                    im = doc["images"][src]
                    bv = doc["bufferViews"][im["bufferView"]]
                    raw = np.frombuffer(binv, np.uint8, bv["byteLength"], bv.get("byteOffset", 0))
                    bgr = cv2.imdecode(raw, cv2.IMREAD_COLOR)
                    images[src] = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
                d["texture"] = images[src]
            prims.append(d)
        mesh_cache[mi] = prims
        return prims

    for ci in root.get("children", []):
        node = doc["nodes"][ci]
        if "mesh" not in node:
            continue
        inst = None
        ext = node.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        off, nsc = node_offset_scale(node)
        if ext is not None:
            t, q, sc = instance_trs(doc, binv, node)
            a = ext["attributes"]  # _COLOR_0: per-instance linear colour multiplier (trees' crown colour)
            c = (accessor_array(doc, binv, a["_COLOR_0"]).astype(np.float32) if "_COLOR_0" in a
                 else np.ones((len(t), 3), np.float32))
            inst = {"t": t.astype(np.float32), "q": q.astype(np.float32), "s": sc.astype(np.float32), "c": c}
        for d in prim_arrays(node["mesh"]):
            if ext is None and (off.any() or (nsc != 1).any()):
                # the node's translation / uniform scale (the dequantization of KHR_mesh_quantization)
                d = dict(d, positions=(d["positions"].astype(np.float64) * nsc + off).astype(np.float32))
            out.append(dict(d, instances=inst, name=node.get("name", ""),
                            model_id=node.get("extras", {}).get("model_id") if inst is not None else None))
    return SceneBuffers(out, tuple(meta["origin"]), tuple(meta["bounds"]))


def _impostor(ctx, prog, model, light, ambient, res: int = 48, ss: int = 4):
    """Top-down impostor of a crop model: an RGBA texture (premultiplied sRGB) and a quad.

    The model is drawn once, from straight above with the scene's lighting, into a
    ``res``-pixel square covering its horizontal extent; the instances are then drawn as
    one textured horizontal quad each (2 triangles instead of a few hundred).  Seen from
    straight above with an orthographic camera the quad shows exactly the model's top view.
    """
    import cv2
    import moderngl

    p = model.positions
    x0, x1 = float(p[:, 0].min()), float(p[:, 0].max())
    z0, z1 = float(p[:, 2].min()), float(p[:, 2].max())
    cx, cz = (x0 + x1) / 2, (z0 + z1) / 2
    half = max(x1 - x0, z1 - z0) / 2 * 1.02 + 1e-3
    x0, x1, z0, z1 = cx - half, cx + half, cz - half, cz + half
    ymax = float(p[:, 1].max()) + 0.01
    m = np.zeros((4, 4))
    m[0, 0], m[0, 3] = 1.0 / half, -cx / half
    m[1, 2], m[1, 3] = -1.0 / half, cz / half  # north (-z) up
    m[2, 1], m[2, 3] = -2.0 / (ymax + 0.02), 1.0 - 0.02 / (ymax + 0.02)
    m[3, 3] = 1.0
    n = res * ss
    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((n, n), 4)], depth_attachment=ctx.depth_renderbuffer((n, n)))
    fbo.use()
    ctx.viewport = (0, 0, n, n)
    fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
    prog["mvp"].write(m.T.astype("f4").tobytes())
    prog["use_tex"].value = 0
    cols = model.colors.astype(np.float32) / 255.0
    vdata = np.hstack([p, model.normals, cols, np.zeros((len(p), 2), np.float32)]).astype("f4")
    vbo = ctx.buffer(vdata.tobytes())
    ibo = ctx.buffer(model.indices.astype("u4").tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "3f 3f 4f 2f", "in_pos", "in_nrm", "in_col", "in_uv")], ibo)
    vao.render(moderngl.TRIANGLES)
    raw = np.frombuffer(fbo.read(components=4, alignment=1), np.uint8).reshape(n, n, 4).astype(np.float32)
    for o in (vao, vbo, ibo, fbo):
        o.release()
    raw[..., 3:4] = (raw[..., 3:4] > 0) * 255.0  # drawn pixels are opaque
    a = raw[..., 3:4] / 255.0
    prem = np.concatenate([raw[..., :3] * a, raw[..., 3:4]], axis=2)
    small = cv2.resize(prem, (res, res), interpolation=cv2.INTER_AREA)
    tex = ctx.texture((res, res), 4, np.clip(np.round(small), 0, 255).astype(np.uint8).tobytes())
    tex.build_mipmaps()
    tex.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
    tex.repeat_x = tex.repeat_y = False
    # quad at 70 % of the height (above the ground on any plausible slope), uv as rendered:
    # texture row 0 (v = 0) is the bottom of the framebuffer = south (+z)
    yq = 0.7 * ymax
    quad = np.array([[x0, yq, z1, 0, 0], [x1, yq, z1, 1, 0], [x1, yq, z0, 1, 1], [x0, yq, z0, 0, 1]], np.float32)
    return tex, quad


def _ortho(bounds, origin, y_range) -> np.ndarray:
    """Column-major-ready MVP (row-major numpy here) for a top-down orthographic view."""
    x0, y0, x1, y1 = bounds
    ox, oy, _ = origin
    lx0, lx1 = x0 - ox, x1 - ox
    # local z = -(north - oy): north edge y1 -> z = -(y1 - oy) at the top of the image
    ln0, ln1 = y0 - oy, y1 - oy
    ymin, ymax = y_range
    m = np.zeros((4, 4))
    m[0, 0] = 2.0 / (lx1 - lx0)
    m[0, 3] = -(lx1 + lx0) / (lx1 - lx0)
    # NDC y = (north - mid) * 2 / h, north = -z
    m[1, 2] = -2.0 / (ln1 - ln0)
    m[1, 3] = -(ln1 + ln0) / (ln1 - ln0)
    # depth: higher (larger y) is nearer -> smaller NDC z
    m[2, 1] = -2.0 / (ymax - ymin)
    m[2, 3] = (ymax + ymin) / (ymax - ymin)
    m[3, 3] = 1.0
    return m


def perspective_view(eye, target, fov_deg: float = 50.0, aspect: float = 16 / 10, near: float = 0.3,
                     far: float = 3000.0) -> np.ndarray:
    """Model-view-projection matrix of a perspective camera in a tile's local glTF frame
    (metres, x east, y up, z south), for :func:`render_topdown`'s ``view_mvp``."""
    e = np.asarray(eye, np.float64)
    f = np.asarray(target, np.float64) - e
    f /= np.linalg.norm(f)
    up = np.array([0.0, 1.0, 0.0])
    sd = np.cross(f, up)
    sd /= np.linalg.norm(sd)
    u = np.cross(sd, f)
    view = np.eye(4)
    view[0, :3], view[1, :3], view[2, :3] = sd, u, -f
    view[:3, 3] = -view[:3, :3] @ e
    t = 1.0 / np.tan(np.radians(fov_deg) / 2)
    proj = np.zeros((4, 4))
    proj[0, 0], proj[1, 1] = t / aspect, t
    proj[2, 2], proj[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    proj[3, 2] = -1.0
    return proj @ view


def egl_context():
    """A headless moderngl context on Mesa EGL (llvmpipe on CPU).

    Mesa's llvmpipe and triton (which torch imports lazily, e.g. with its first optimizer
    step) each bundle LLVM; importing triton *after* an llvmpipe context exists crashes the
    process.  The CPU pipeline never uses triton, so it is made unimportable here unless it
    is already loaded (then the order is safe).
    """
    import sys

    import moderngl

    sys.modules.setdefault("triton", None)
    return moderngl.create_standalone_context(backend="egl")


def render_topdown(
    scene,
    bounds: tuple[float, float, float, float] | None = None,
    shape: tuple[int, int] | None = None,
    *,
    pixel_size: float | None = None,
    supersample: int = 2,
    light: tuple[float, float, float] = (0.35, 0.85, 0.40),
    ambient: float = 0.45,
    background: tuple[int, int, int] = (0, 0, 0),
    buffers: SceneBuffers | None = None,
    impostors: bool = True,
    view_mvp: np.ndarray | None = None,
    crops: dict | None = None,
    coverage: bool = False,
):
    """Render a tile scene from straight above with an orthographic camera.

    With ``view_mvp`` (e.g. from :func:`perspective_view`) the same renderer draws any other
    view (an eye-level picture); crops are then drawn as full geometry.

    Parameters
    ----------
    scene : bytes or TileScene
        The tile's glb.
    bounds : tuple, optional
        ``(x0, y0, x1, y1)`` CRS extent of the image (default: the tile's core bounds);
        pass the imagery tile's bounds so the render aligns with it.
    shape : (H, W), optional
        Output size in pixels (default: from ``pixel_size``).
    pixel_size : float, optional
        Ground size of one pixel when ``shape`` is not given (default 0.5 m).
    supersample : int
        Render at ``supersample`` times the resolution and area-average down (1-4).
    light : tuple
        Direction towards the sun in the glTF frame (x east, y up, z south).
    ambient : float
        Share of light that reaches surfaces facing away from the sun.
    background : tuple
        sRGB colour where nothing is drawn.
    impostors : bool
        Draw crop instances as top-down impostors of their models (one textured quad per
        plant, rendered once per model from the model itself; exact for this straight-down
        orthographic view up to the texture resolution); trees, terrain and roads are
        always drawn as geometry.
    crops : dict of CropParams, optional
        The crop table the scene's crop models come from (default: the built-in registry).
    coverage : bool
        Also return the share of each pixel covered by anything drawn (0..1, from the
        supersamples); the colour is then that of the drawn part alone (un-mixed from the
        background). Used for the halo of a tile render: there only the tile's own plants and
        trees that overhang its core are drawn, and the region render lays them over the
        neighbour's core (:mod:`farm_pipeline.scene.region_render`).

    Returns
    -------
    ndarray (H, W, 3) uint8, row 0 north; with ``coverage``, ``(image, coverage)`` with
    coverage (H, W) float32.

    Raises
    ------
    ConfigError
        On invalid sizes; ``ImportError`` if moderngl is not installed.
    """
    import cv2

    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    import moderngl

    sb = buffers if buffers is not None else scene_buffers(scene)
    (x0, y0, x1, y1), h, w, ss = _render_size(sb, bounds, shape, pixel_size, supersample)
    lt = np.asarray(light, dtype=np.float64)
    lt = lt / np.linalg.norm(lt)
    if lt[1] <= 0:
        raise ConfigError("light", "the sun must be above the horizon (light[1] > 0)")
    mvp = _ortho((x0, y0, x1, y1), sb.origin, _depth_range(sb))
    if view_mvp is not None:
        mvp = np.asarray(view_mvp, dtype=np.float64)
        impostors = False

    ctx = egl_context()
    try:
        fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((w * ss, h * ss), 4)],
                              depth_attachment=ctx.depth_renderbuffer((w * ss, h * ss)))
        fbo.use()
        ctx.viewport = (0, 0, w * ss, h * ss)
        bg = np.asarray(background, dtype=np.float64) / 255.0
        fbo.clear(*bg, 0.0 if coverage else 1.0, depth=1.0)
        ctx.enable(moderngl.DEPTH_TEST)
        prog_m = ctx.program(vertex_shader=_VS_MESH, fragment_shader=_FS)
        prog_i = ctx.program(vertex_shader=_VS_INST, fragment_shader=_FS)
        prog_q = ctx.program(vertex_shader=_VS_IMP, fragment_shader=_FS_IMP)
        for p in (prog_m, prog_i):
            p["light"].value = tuple(float(v) for v in lt)
            p["ambient"].value = float(ambient)
            if "tex" in p:
                p["tex"].value = 0
        imp = _crop_impostors(ctx, prog_m, sb, lt, ambient, crops) if impostors else {}
        fbo.use()
        ctx.viewport = (0, 0, w * ss, h * ss)
        for p in (prog_m, prog_i, prog_q):
            p["mvp"].write(mvp.T.astype("f4").tobytes())
        prog_q["tex"].value = 0
        textures = {}
        for m in sb.meshes:
            vdata = np.hstack([m["positions"], m["normals"], m["colors"], m["uv"]]).astype("f4")
            vbo = ctx.buffer(vdata.tobytes())
            ibo = ctx.buffer(m["indices"].astype("u4").tobytes())
            if m["instances"] is None:
                _draw_mesh(ctx, prog_m, m, vbo, ibo, textures)
            elif m.get("model_id") in imp:
                _draw_impostors(ctx, prog_q, m, imp[m["model_id"]])
            elif len(m["instances"]["t"]):
                _draw_instances(ctx, prog_i, m, vbo, ibo)
            vbo.release()
            ibo.release()
        nc = 4 if coverage else 3
        raw = fbo.read(components=nc, alignment=1)
        img = np.frombuffer(raw, dtype=np.uint8).reshape(h * ss, w * ss, nc)[::-1]
    finally:
        ctx.release()
    alpha = img[..., 3] if coverage else None
    img = np.ascontiguousarray(img[..., :3])
    if ss > 1:
        img = cv2.resize(img, (w, h), interpolation=cv2.INTER_AREA)
    if not coverage:
        return np.ascontiguousarray(img)
    # every fragment writes alpha 1 over a background of alpha 0: the mean alpha of a pixel's
    # supersamples is its coverage, and the drawn colour is (mean - (1 - a) bg) / a (fully
    # covered pixels are left exactly as without coverage)
    a = alpha.astype(np.float32) / 255.0
    if ss > 1:
        a = cv2.resize(a, (w, h), interpolation=cv2.INTER_AREA)
    part = (a > 1e-6) & (a < 1.0 - 1e-6)
    if part.any():
        f = img[part].astype(np.float32) - (1.0 - a[part])[:, None] * (bg[None, :].astype(np.float32) * 255.0)
        img[part] = np.clip(np.rint(f / a[part][:, None]), 0, 255).astype(np.uint8)
    return np.ascontiguousarray(img), a.astype(np.float32)


def overhang_mask(coverage: np.ndarray, core: tuple[slice, slice], *, min_cover: float = 0.5) -> np.ndarray:
    """The halo pixels of a tile render over tile + halo (``core``: the ``(rows, cols)`` slices
    of the core in it) that are at least ``min_cover`` covered by the tile's own objects: its
    plants, trees and ribbons overhanging its core (the terrain is the core's only). A pixel
    covered by half or more is kept with its un-mixed colour, one covered less is left to the
    neighbour: the canopy area carried across the seam is unbiased to half a pixel."""
    valid = np.asarray(coverage) >= float(min_cover)
    valid[core] = False
    return valid


def _render_size(sb: SceneBuffers, bounds, shape, pixel_size, supersample):
    """Checked image extent, output size and supersampling factor of a render."""
    if bounds is None:
        bounds = sb.bounds
    x0, y0, x1, y1 = (float(v) for v in bounds)
    if not (x1 > x0 and y1 > y0):
        raise ConfigError("bounds", f"empty bounds {bounds}")
    if shape is None:
        px = 0.5 if pixel_size is None else float(pixel_size)
        shape = (int(round((y1 - y0) / px)), int(round((x1 - x0) / px)))
    h, w = int(shape[0]), int(shape[1])
    ss = int(supersample)
    if not (1 <= ss <= 4) or h < 1 or w < 1 or h * ss > 16384 or w * ss > 16384:
        raise ConfigError("shape", f"invalid render size {shape} x{supersample}")
    return (x0, y0, x1, y1), h, w, ss


def _depth_range(sb: SceneBuffers) -> tuple[float, float]:
    """Vertical range of everything drawn (for the depth mapping), with 1 m of margin."""
    ys = [0.0]
    for m in sb.meshes:
        if m["instances"] is None:
            ys += [float(m["positions"][:, 1].min()), float(m["positions"][:, 1].max())]
        elif len(m["instances"]["t"]):
            top = float(np.abs(m["positions"]).max()) * float(np.abs(m["instances"]["s"]).max())
            ys += [float(m["instances"]["t"][:, 1].min()) - top, float(m["instances"]["t"][:, 1].max()) + top]
    return (min(ys) - 1.0, max(ys) + 1.0)


def _crop_impostors(ctx, prog_m, sb: SceneBuffers, light, ambient, crops) -> dict:
    """model id -> (texture, quad) of the top-down impostor of each crop model drawn."""
    from farm_pipeline.scene.plants import get_model

    imp = {}
    for m in sb.meshes:
        mid = m.get("model_id")
        if m["instances"] is None or mid is None or mid in imp or len(m["instances"]["t"]) == 0:
            continue
        try:
            model = get_model(mid, crops)
        except Exception:  # noqa: BLE001 - not one of ours: draw its geometry
            continue
        if model.kind == "crop":
            imp[mid] = _impostor(ctx, prog_m, model, light, ambient)
    return imp


def _draw_mesh(ctx, prog, m: dict, vbo, ibo, textures: dict) -> None:
    """One plain (non-instanced) mesh: terrain, road ribbons, ground; textured when it has one."""
    import moderngl

    tex = m["texture"]
    if tex is not None:
        key = id(tex)
        if key not in textures:
            t = ctx.texture((tex.shape[1], tex.shape[0]), 3, np.ascontiguousarray(tex).tobytes())
            t.build_mipmaps()
            t.filter = (moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR)
            t.repeat_x = t.repeat_y = False
            textures[key] = t
        textures[key].use(0)
    prog["use_tex"].value = 1 if tex is not None else 0
    vao = ctx.vertex_array(prog, [(vbo, "3f 3f 4f 2f", "in_pos", "in_nrm", "in_col", "in_uv")], ibo)
    vao.render(moderngl.TRIANGLES)


def _draw_impostors(ctx, prog_q, m: dict, impostor) -> None:
    """Crop instances as one textured quad each (in chunks of 2^20 instances)."""
    import moderngl

    tex, quad = impostor
    tex.use(0)
    inst = m["instances"]
    n = len(inst["t"])
    qbo = ctx.buffer(quad.astype("f4").tobytes())
    qib = ctx.buffer(np.array([0, 1, 2, 0, 2, 3], "u4").tobytes())
    idata = np.hstack([inst["t"], inst["q"], inst["s"]]).astype("f4")
    step = 1 << 20
    for s0 in range(0, n, step):
        chunk = idata[s0 : s0 + step]
        ib = ctx.buffer(chunk.tobytes())
        vao = ctx.vertex_array(prog_q, [(qbo, "3f 2f", "in_pos", "in_uv"),
                                        (ib, "3f 4f 3f/i", "i_t", "i_q", "i_s")], qib)
        vao.render(moderngl.TRIANGLES, instances=len(chunk))
        vao.release()
        ib.release()
    qbo.release()
    qib.release()


def _draw_instances(ctx, prog, m: dict, vbo, ibo) -> None:
    """Instanced geometry (trees, crops without impostors), in chunks to bound driver memory."""
    import moderngl

    inst = m["instances"]
    n = len(inst["t"])
    prog["use_tex"].value = 0
    idata = np.hstack([inst["t"], inst["q"], inst["s"], inst.get("c", np.ones((n, 3), np.float32))]).astype("f4")
    step = 1 << 18
    for s0 in range(0, n, step):
        chunk = idata[s0 : s0 + step]
        ib = ctx.buffer(chunk.tobytes())
        vao = ctx.vertex_array(prog, [(vbo, "3f 3f 4f 8x", "in_pos", "in_nrm", "in_col"),
                                      (ib, "3f 4f 3f 3f/i", "i_t", "i_q", "i_s", "i_c")], ibo)
        vao.render(moderngl.TRIANGLES, instances=len(chunk))
        vao.release()
        ib.release()

"""Binary glTF 2.0: a minimal deterministic writer (one buffer, sorted JSON) and reader.

Used by the tile scenes (:mod:`farm_pipeline.scene.build`) and the 3D Tiles LOD contents
(:mod:`farm_pipeline.io.tiles3d`).
"""

from __future__ import annotations

import json
import math
import struct

import numpy as np

from farm_pipeline import __version__
from farm_pipeline.core.errors import InputError

__all__ = ["Gltf", "write_glb", "read_glb", "accessor_array", "accessor_bounds", "node_offset_scale",
           "instance_trs", "subset_glb", "quantize_positions", "crs_text"]

_GLB_MAGIC = 0x46546C67
_CHUNK_JSON = 0x4E4F534A
_CHUNK_BIN = 0x004E4942
_FLOAT, _BYTE, _UBYTE, _SHORT, _USHORT, _UINT = 5126, 5120, 5121, 5122, 5123, 5125
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963


# ----------------------------------------------------------------------------- glb writer


class Gltf:
    """Minimal glTF 2.0 document builder with one binary buffer."""

    def __init__(self):
        self.doc = {"asset": {"version": "2.0", "generator": f"farm-scene {__version__}"},
                    "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "materials": [],
                    "nodes": [], "scenes": [], "scene": 0}
        self.chunks: list[bytes] = []
        self.offset = 0

    def view(self, data: bytes, target: int | None = None, align: int = 4, stride: int | None = None) -> int:
        pad = (-self.offset) % align
        if pad:
            self.chunks.append(b"\0" * pad)
            self.offset += pad
        v = {"buffer": 0, "byteOffset": self.offset, "byteLength": len(data)}
        if target is not None:
            v["target"] = target
        if stride is not None:
            v["byteStride"] = int(stride)
        self.chunks.append(data)
        self.offset += len(data)
        self.doc["bufferViews"].append(v)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, arr: np.ndarray, type_: str, *, normalized=False, minmax=False, target=None) -> int:
        """Accessor of ``arr`` ``(N, k)``.  Where ``k`` is larger than the type's components
        (padding, e.g. int16 VEC3 stored as 4 shorts so each element is 4-byte aligned), the
        buffer view gets that ``byteStride`` and the extra components are ignored."""
        comp = {np.dtype(np.float32): _FLOAT, np.dtype(np.uint8): _UBYTE, np.dtype(np.int16): _SHORT,
                np.dtype(np.uint16): _USHORT, np.dtype(np.uint32): _UINT, np.dtype(np.int8): _BYTE}[arr.dtype]
        arr = np.ascontiguousarray(arr)
        nc = _NCOMP[type_]
        stride = None
        if type_ != "SCALAR" and arr.ndim == 2 and arr.shape[1] > nc:
            stride = arr.shape[1] * arr.dtype.itemsize
        a = {"bufferView": self.view(arr.tobytes(), target, stride=stride), "componentType": comp,
             "count": int(arr.shape[0]) if type_ != "SCALAR" else int(arr.size), "type": type_}
        if normalized:
            a["normalized"] = True
        if minmax and arr.size:
            flat = arr.reshape(arr.shape[0], -1)[:, :nc] if type_ != "SCALAR" else arr.reshape(-1, 1)
            a["min"] = [float(v) if comp == _FLOAT else int(v) for v in flat.min(axis=0)]
            a["max"] = [float(v) if comp == _FLOAT else int(v) for v in flat.max(axis=0)]
        self.doc["accessors"].append(a)
        return len(self.doc["accessors"]) - 1

    def add(self, key: str, obj: dict) -> int:
        self.doc.setdefault(key, []).append(obj)
        return len(self.doc[key]) - 1

    def mesh(self, name, positions, normals, indices, material, colors=None, uv=None, *,
             quantize_position: bool = False, quantize: bool = False):
        """A mesh of one triangle primitive; returns its index.

        ``quantize`` stores normals as normalised int8 and texture coordinates as normalised
        uint16 (``KHR_mesh_quantization``).  ``quantize_position`` also stores positions as
        normalised int16 and returns ``(index, node_transform)``: the node that draws the mesh
        must carry that ``translation`` / ``scale`` (:func:`quantize_positions`, the
        dequantization transform).
        """
        xform = None
        if quantize_position:
            q, xform = quantize_positions(positions)
            pos = self.accessor(q, "VEC3", normalized=True, minmax=True, target=_ARRAY_BUFFER)
        else:
            pos = self.accessor(positions.astype(np.float32), "VEC3", minmax=True, target=_ARRAY_BUFFER)
        if quantize or quantize_position:
            self.use("KHR_mesh_quantization", required=True)
            n8 = np.zeros((len(normals), 4), np.int8)
            n8[:, :3] = np.round(np.clip(np.asarray(normals, np.float64), -1, 1) * 127)
            nrm = self.accessor(n8, "VEC3", normalized=True, target=_ARRAY_BUFFER)
        else:
            nrm = self.accessor(normals.astype(np.float32), "VEC3", target=_ARRAY_BUFFER)
        attrs = {"POSITION": pos, "NORMAL": nrm}
        if colors is not None:
            attrs["COLOR_0"] = self.accessor(colors.astype(np.uint8), "VEC4", normalized=True, target=_ARRAY_BUFFER)
        if uv is not None:
            if quantize or quantize_position:
                u16 = np.round(np.clip(np.asarray(uv, np.float64), 0, 1) * 65535).astype(np.uint16)
                attrs["TEXCOORD_0"] = self.accessor(u16, "VEC2", normalized=True, target=_ARRAY_BUFFER)
            else:
                attrs["TEXCOORD_0"] = self.accessor(uv.astype(np.float32), "VEC2", target=_ARRAY_BUFFER)
        idt = np.uint16 if len(positions) < 65535 else np.uint32
        ind = self.accessor(np.asarray(indices).reshape(-1).astype(idt), "SCALAR", target=_ELEMENT_ARRAY_BUFFER)
        mi = self.add("meshes", {"name": name, "primitives": [{"attributes": attrs, "indices": ind,
                                                                "material": material, "mode": 4}]})
        return (mi, xform) if quantize_position else mi

    def use(self, ext: str, required: bool = False) -> None:
        """Declare an extension in ``extensionsUsed`` (and ``extensionsRequired``), once."""
        used = self.doc.setdefault("extensionsUsed", [])
        if ext not in used:
            used.append(ext)
        if required:
            req = self.doc.setdefault("extensionsRequired", [])
            if ext not in req:
                req.append(ext)

    def to_bytes(self) -> bytes:
        doc = self.doc
        doc["buffers"] = [{"byteLength": self.offset}]
        for k in [k for k, v in doc.items() if isinstance(v, list) and not v]:
            del doc[k]
        js = json.dumps(doc, sort_keys=True, separators=(",", ":"), allow_nan=False).encode()
        js += b" " * ((-len(js)) % 4)
        binpad = (-self.offset) % 4
        total = 12 + 8 + len(js) + 8 + self.offset + binpad
        head = (struct.pack("<III", _GLB_MAGIC, 2, total) + struct.pack("<II", len(js), _CHUNK_JSON) + js
                + struct.pack("<II", self.offset + binpad, _CHUNK_BIN))
        chunks, self.chunks = self.chunks, []
        return b"".join([head, *chunks, b"\0" * binpad])  # one copy of the buffers


def quantize_positions(positions) -> tuple[np.ndarray, dict]:
    """Positions ``(N, 3)`` as normalised int16 (padded to 4 shorts: 4-byte aligned elements)
    and the node transform ``{"translation", "scale"}`` that dequantizes them
    (``KHR_mesh_quantization``).

    The scale is uniform (normals stay correct under the node transform) and a power-of-two
    fraction of the extent, and the offset is snapped to the quantization step, so meshes of the
    same size (neighbouring tiles' terrains) share one lattice and their borders stay identical.
    """
    p = np.asarray(positions, np.float64).reshape(-1, 3)
    if not len(p):
        return np.zeros((0, 4), np.int16), {"translation": [0.0, 0.0, 0.0], "scale": [1.0, 1.0, 1.0]}
    lo, hi = p.min(axis=0), p.max(axis=0)
    half = float(max((hi - lo).max() / 2.0, 1e-6))
    s = 2.0 ** math.ceil(math.log2(half * (1 + 1e-9))) * 1.0001  # >= half, stable across similar extents
    step = s / 32767.0
    c = np.round((lo + hi) / 2.0 / step) * step
    q = np.zeros((len(p), 4), np.int16)
    q[:, :3] = np.clip(np.round((p - c) / step), -32767, 32767)
    return q, {"translation": [float(v) for v in c], "scale": [s, s, s]}


def crs_text(crs) -> str | None:
    if crs is None:
        return None
    try:
        from pyproj import CRS

        c = CRS.from_user_input(crs if not hasattr(crs, "to_wkt") else crs.to_wkt())
        epsg = c.to_epsg()
        return f"EPSG:{epsg}" if epsg else c.to_wkt()
    except Exception:  # noqa: BLE001 - a CRS pyproj cannot parse is kept as text
        return str(crs)


def write_glb(path, data: bytes) -> None:
    """Write glb bytes atomically (temp file + rename, :mod:`farm_pipeline.core.atomic`)."""
    from farm_pipeline.core.atomic import write_bytes_atomic

    write_bytes_atomic(path, data)



# ----------------------------------------------------------------------------- glb reader


def read_glb(data: bytes) -> tuple[dict, memoryview]:
    """Split glb bytes into the JSON document and the BIN chunk.

    Raises
    ------
    InputError
        If the bytes are not a glTF 2.0 binary.
    """
    if len(data) < 20:
        raise InputError("glb", "too short for a glTF binary")
    magic, version, length = struct.unpack_from("<III", data, 0)
    if magic != _GLB_MAGIC or version != 2 or length != len(data):
        raise InputError("glb", f"not a glTF 2.0 binary (magic {magic:#x}, version {version}, length {length})")
    jlen, jtype = struct.unpack_from("<II", data, 12)
    if jtype != _CHUNK_JSON:
        raise InputError("glb", "first chunk is not JSON")
    doc = json.loads(bytes(data[20 : 20 + jlen]))
    off = 20 + jlen
    binv = memoryview(b"")
    if off + 8 <= len(data):
        blen, btype = struct.unpack_from("<II", data, off)
        if btype == _CHUNK_BIN:
            binv = memoryview(data)[off + 8 : off + 8 + blen]
    return doc, binv


_NCOMP = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
_DT = {_FLOAT: np.float32, _UBYTE: np.uint8, _SHORT: np.int16, _USHORT: np.uint16, _UINT: np.uint32, 5120: np.int8}


def accessor_array(doc: dict, binv, index: int, *, denormalize: bool = True) -> np.ndarray:
    """An accessor's data as a numpy array ``(count, ncomp)`` (normalised ints -> float)."""
    a = doc["accessors"][index]
    bv = doc["bufferViews"][a["bufferView"]]
    dt = np.dtype(_DT[a["componentType"]])
    nc = _NCOMP[a["type"]]
    stride = bv.get("byteStride", dt.itemsize * nc)
    start = bv.get("byteOffset", 0) + a.get("byteOffset", 0)
    raw = np.frombuffer(binv, dtype=np.uint8, count=bv["byteLength"], offset=bv.get("byteOffset", 0))
    rel = start - bv.get("byteOffset", 0)
    arr = np.lib.stride_tricks.as_strided(raw[rel:].view(np.uint8), shape=(a["count"], nc * dt.itemsize),
                                          strides=(stride, 1)).copy().view(dt).reshape(a["count"], nc)
    if denormalize and a.get("normalized"):
        info = np.iinfo(dt)
        arr = np.maximum(arr.astype(np.float32) / info.max, -1.0)
    return arr




def accessor_bounds(doc: dict, index: int) -> tuple[np.ndarray, np.ndarray]:
    """An accessor's ``min`` / ``max`` as floats (normalised integers -> -1..1 / 0..1)."""
    a = doc["accessors"][index]
    lo, hi = np.array(a["min"], np.float64), np.array(a["max"], np.float64)
    if a.get("normalized"):
        mx = float(np.iinfo(_DT[a["componentType"]]).max)
        lo, hi = np.maximum(lo / mx, -1.0), np.maximum(hi / mx, -1.0)
    return lo, hi


def node_offset_scale(node: dict) -> tuple[np.ndarray, np.ndarray]:
    """A node's ``translation`` and ``scale`` (the writers here never rotate a node nor use a matrix)."""
    if "matrix" in node or "rotation" in node:
        raise InputError("glb", f"node {node.get('name', '')!r}: rotated / matrix nodes are not read here")
    return (np.array(node.get("translation", (0.0, 0.0, 0.0)), np.float64),
            np.array(node.get("scale", (1.0, 1.0, 1.0)), np.float64))


def instance_trs(doc: dict, binv, node: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``EXT_mesh_gpu_instancing`` translations (in the node's parent frame: the node's own
    ``translation`` / ``scale`` applied), unit quaternions and scales ``(N, 3/4/3)`` float64, with
    the defaults of absent attributes."""
    a = node["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]
    n = doc["accessors"][next(iter(a.values()))]["count"]
    off, sc = node_offset_scale(node)
    t = accessor_array(doc, binv, a["TRANSLATION"]).astype(np.float64) if "TRANSLATION" in a else np.zeros((n, 3))
    q = accessor_array(doc, binv, a["ROTATION"]).astype(np.float64) if "ROTATION" in a else np.tile([0, 0, 0, 1.0], (n, 1))
    s = accessor_array(doc, binv, a["SCALE"]).astype(np.float64) if "SCALE" in a else np.ones((n, 3))
    return t * sc + off, q, s * sc


def subset_glb(data: bytes, keep_nodes, *, name: str = "", extras: dict | None = None) -> bytes:
    """A new glb with only the nodes ``keep_nodes`` (indices, children of one new root node) and
    what they use: meshes, accessors, buffer views, materials, textures, images, samplers and
    their ``EXT_structural_metadata`` property tables.  Buffer contents are copied, not
    re-encoded, so the subset is byte-deterministic."""
    return compose_glb([(data, keep_nodes)], name=name, extras=extras)


def combine_glbs(parts, *, name: str = "", extras: dict | None = None) -> bytes:
    """One glb of several (e.g. a tile's streamed contents, :func:`farm_pipeline.io.tiles3d.split_tile_contents`):
    the children of each part's root node, in order, under one new root node
    (:func:`compose_glb`; equal buffer views, accessors and meshes are stored once)."""
    srcs = []
    for data in parts:
        doc, _ = read_glb(data)
        root = doc["nodes"][doc["scenes"][doc.get("scene", 0)]["nodes"][0]]
        srcs.append((data, root.get("children", [])))
    return compose_glb(srcs, name=name, extras=extras)


def compose_glb(sources, *, name: str = "", extras: dict | None = None) -> bytes:
    """A new glb with the nodes ``keep`` of each ``(glb bytes, keep)`` in ``sources`` (children of one
    new root node) and what they use: meshes, accessors, buffer views, materials, textures, images,
    samplers and their ``EXT_structural_metadata`` property tables (the sources must share one
    metadata schema).  Buffer contents are copied, not re-encoded; equal buffer views (bytes,
    target, stride), accessors and meshes are stored once.  Byte-deterministic."""
    g = Gltf()
    out = g.doc
    views: dict = {}
    objs: dict = {}  # (kind, canonical JSON) -> index in the output
    tables: list[dict] = []
    kids = []
    schema = None
    used, ext_order, req_order = set(), [], []

    def dedup(kind, o):
        key = (kind, json.dumps(o, sort_keys=True))
        if key not in objs:
            objs[key] = g.add(kind, o)
        return objs[key]

    for si, (data, keep_nodes) in enumerate(sources):
        doc, binv = read_glb(data)
        if si == 0:
            out["asset"] = doc["asset"]
        maps: dict[str, dict[int, int]] = {k: {} for k in ("bufferViews", "accessors", "meshes", "materials",
                                                           "textures", "images", "samplers")}

        def bview(i, doc=doc, binv=binv, maps=maps):
            if i not in maps["bufferViews"]:
                bv = doc["bufferViews"][i]
                raw = bytes(binv[bv.get("byteOffset", 0): bv.get("byteOffset", 0) + bv["byteLength"]])
                key = (raw, bv.get("target"), bv.get("byteStride"))
                if key not in views:
                    views[key] = g.view(raw, bv.get("target"), align=8, stride=bv.get("byteStride"))
                maps["bufferViews"][i] = views[key]
            return maps["bufferViews"][i]

        def acc(i, doc=doc, maps=maps, bview=bview):
            if i not in maps["accessors"]:
                a = dict(doc["accessors"][i])
                a["bufferView"] = bview(a["bufferView"])
                maps["accessors"][i] = dedup("accessors", a)
            return maps["accessors"][i]

        def simple(kind, i, fix, doc=doc, maps=maps):
            if i not in maps[kind]:
                o = json.loads(json.dumps(doc[kind][i]))
                fix(o)
                maps[kind][i] = dedup(kind, o)
            return maps[kind][i]

        def fix_image(o, bview=bview):
            if "bufferView" in o:
                o["bufferView"] = bview(o["bufferView"])

        def fix_texture(o, simple=simple, fix_image=fix_image):
            if "source" in o:
                o["source"] = simple("images", o["source"], fix_image)
            if "sampler" in o:
                o["sampler"] = simple("samplers", o["sampler"], lambda _: None)

        def fix_material(o, simple=simple, fix_texture=fix_texture):
            def walk(d):
                for k, v in d.items():
                    if isinstance(v, dict):
                        if k.endswith("Texture") and "index" in v:
                            v["index"] = simple("textures", v["index"], fix_texture)
                        else:
                            walk(v)
            walk(o)

        def fix_mesh(o, acc=acc, simple=simple, fix_material=fix_material):
            for p in o["primitives"]:
                p["attributes"] = {k: acc(v) for k, v in p["attributes"].items()}
                if "indices" in p:
                    p["indices"] = acc(p["indices"])
                if "material" in p:
                    p["material"] = simple("materials", p["material"], fix_material)

        meta = doc.get("extensions", {}).get("EXT_structural_metadata")
        for ni in keep_nodes:
            n = json.loads(json.dumps(doc["nodes"][ni]))
            n.pop("children", None)
            if "mesh" in n:
                n["mesh"] = simple("meshes", n["mesh"], fix_mesh)
            ext = n.get("extensions", {})
            if "EXT_mesh_gpu_instancing" in ext:
                at = ext["EXT_mesh_gpu_instancing"]["attributes"]
                ext["EXT_mesh_gpu_instancing"]["attributes"] = {k: acc(v) for k, v in at.items()}
            for fid in ext.get("EXT_instance_features", {}).get("featureIds", []):
                if "propertyTable" in fid and meta is not None:
                    if schema is None:
                        schema = meta["schema"]
                    elif meta["schema"] != schema:
                        raise InputError("glb", "parts with different EXT_structural_metadata schemas cannot be combined")
                    t = json.loads(json.dumps(meta["propertyTables"][fid["propertyTable"]]))
                    for p in t["properties"].values():
                        for k in ("values", "arrayOffsets", "stringOffsets"):
                            if k in p:
                                p[k] = bview(p[k])
                    tables.append(t)
                    fid["propertyTable"] = len(tables) - 1
            used.update(ext)
            kids.append(g.add("nodes", n))
        if "KHR_mesh_quantization" in doc.get("extensionsUsed", []) and maps["meshes"]:
            used.add("KHR_mesh_quantization")
        ext_order += [e for e in doc.get("extensionsUsed", []) if e not in ext_order]
        req_order += [e for e in doc.get("extensionsRequired", []) if e not in req_order]
    if tables:
        used.add("EXT_structural_metadata")
        out["extensions"] = {"EXT_structural_metadata": {"schema": schema, "propertyTables": tables}}
    order = [e for e in ext_order if e in used]
    if order:
        out["extensionsUsed"] = order
    req = [e for e in req_order if e in used]
    if req:
        out["extensionsRequired"] = req
    root = {"name": name or "content", "children": kids}
    if extras is not None:
        root["extras"] = extras
    r = g.add("nodes", root)
    out["scenes"] = [{"name": name or "content", "nodes": [r]}]
    out["scene"] = 0
    return g.to_bytes()

"""Binary glTF 2.0: a minimal deterministic writer (one buffer, sorted JSON) and reader.

Used by the tile scenes (:mod:`farm_pipeline.scene.build`) and the 3D Tiles LOD contents
(:mod:`farm_pipeline.io.tiles3d`).
"""

from __future__ import annotations

import json
import struct

import numpy as np

from farm_pipeline import __version__
from farm_pipeline.core.errors import InputError

__all__ = ["Gltf", "write_glb", "read_glb", "accessor_array", "crs_text"]

_GLB_MAGIC = 0x46546C67
_CHUNK_JSON = 0x4E4F534A
_CHUNK_BIN = 0x004E4942
_FLOAT, _UBYTE, _SHORT, _USHORT, _UINT = 5126, 5121, 5122, 5123, 5125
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

    def view(self, data: bytes, target: int | None = None, align: int = 4) -> int:
        pad = (-self.offset) % align
        if pad:
            self.chunks.append(b"\0" * pad)
            self.offset += pad
        v = {"buffer": 0, "byteOffset": self.offset, "byteLength": len(data)}
        if target is not None:
            v["target"] = target
        self.chunks.append(data)
        self.offset += len(data)
        self.doc["bufferViews"].append(v)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, arr: np.ndarray, type_: str, *, normalized=False, minmax=False, target=None) -> int:
        comp = {np.dtype(np.float32): _FLOAT, np.dtype(np.uint8): _UBYTE, np.dtype(np.int16): _SHORT,
                np.dtype(np.uint16): _USHORT, np.dtype(np.uint32): _UINT}[arr.dtype]
        arr = np.ascontiguousarray(arr)
        a = {"bufferView": self.view(arr.tobytes(), target), "componentType": comp,
             "count": int(arr.shape[0]) if type_ != "SCALAR" else int(arr.size), "type": type_}
        if normalized:
            a["normalized"] = True
        if minmax and arr.size:
            flat = arr.reshape(arr.shape[0], -1) if type_ != "SCALAR" else arr.reshape(-1, 1)
            a["min"] = [float(v) if comp == _FLOAT else int(v) for v in flat.min(axis=0)]
            a["max"] = [float(v) if comp == _FLOAT else int(v) for v in flat.max(axis=0)]
        self.doc["accessors"].append(a)
        return len(self.doc["accessors"]) - 1

    def add(self, key: str, obj: dict) -> int:
        self.doc.setdefault(key, []).append(obj)
        return len(self.doc[key]) - 1

    def mesh(self, name, positions, normals, indices, material, colors=None, uv=None) -> int:
        attrs = {"POSITION": self.accessor(positions.astype(np.float32), "VEC3", minmax=True, target=_ARRAY_BUFFER),
                 "NORMAL": self.accessor(normals.astype(np.float32), "VEC3", target=_ARRAY_BUFFER)}
        if colors is not None:
            attrs["COLOR_0"] = self.accessor(colors.astype(np.uint8), "VEC4", normalized=True, target=_ARRAY_BUFFER)
        if uv is not None:
            attrs["TEXCOORD_0"] = self.accessor(uv.astype(np.float32), "VEC2", target=_ARRAY_BUFFER)
        idt = np.uint16 if len(positions) < 65535 else np.uint32
        ind = self.accessor(np.asarray(indices).reshape(-1).astype(idt), "SCALAR", target=_ELEMENT_ARRAY_BUFFER)
        return self.add("meshes", {"name": name, "primitives": [{"attributes": attrs, "indices": ind,
                                                                  "material": material, "mode": 4}]})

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



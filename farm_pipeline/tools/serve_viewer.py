"""Serve the bundled three.js viewer (``viewer/``) and a folder of scene files locally.

Usage::

    python -m farm_pipeline.tools.serve_viewer --data DIR [--host 127.0.0.1] [--port 8123] [--allow-host NAME]

``DIR`` is served under ``/data/``; open

* ``http://127.0.0.1:8123/?glb=data/<tile>.glb`` for one tile (a glb file, or a tile stored as
  its contents, ``<tile>/index.json``: served as the whole tile glb), or
* ``http://127.0.0.1:8123/?tileset=data/tileset.json`` for a region (3DTilesRendererJS), or
* ``http://127.0.0.1:8123/cesium.html?tileset=data/tileset.json`` for the region in CesiumJS,

optionally with ``&view=top``, ``&view=overview`` or ``&view=eye``.  The viewer bundles ``viewer/dist/*.js``
are built with esbuild (``npm ci && npm run build`` in ``viewer/``) when it is missing and
node is available.  Nothing is fetched from the internet.

The server answers only requests whose ``Host`` header names this server (``127.0.0.1``,
``localhost``, ``[::1]`` or the bound host, with the port; more names with ``--allow-host``),
so a web page cannot read the data folder through DNS rebinding; folders are never listed;
an idle connection is closed after 30 s.
"""

from __future__ import annotations

import argparse
import functools
import http.server
import mimetypes
import shutil
import subprocess
import sys
import threading
from pathlib import Path
from urllib.parse import unquote, urlsplit

from farm_pipeline.core.errors import ConfigError

__all__ = ["VIEWER_DIR", "IDLE_TIMEOUT_S", "ensure_bundle", "cesium_dir", "make_server", "serve_in_thread", "main"]

#: seconds an idle connection may hold its thread
IDLE_TIMEOUT_S = 30.0
_LOOPBACK = ("127.0.0.1", "localhost", "[::1]")

VIEWER_DIR = Path(__file__).resolve().parents[2] / "viewer"
mimetypes.add_type("model/gltf-binary", ".glb")
mimetypes.add_type("text/javascript", ".js")
mimetypes.add_type("application/json", ".json")


#: the bundles esbuild makes (committed; rebuilt here when missing)
BUNDLES = {"dist/viewer.js": "src/main.js", "dist/cesium_page.js": "src/cesium_page.js"}
#: CesiumJS's static build, copied into dist/cesium/ by ``npm run build`` (not committed); served
#: from node_modules when the copy is missing
CESIUM_BUILD = Path("node_modules") / "cesium" / "Build" / "Cesium"


def ensure_bundle(viewer_dir: Path = VIEWER_DIR, force: bool = False) -> Path:
    """Path of ``dist/viewer.js``, building the bundles with the local esbuild when missing.

    Raises
    ------
    ConfigError
        If the bundle is missing and cannot be built (node or node_modules absent).
    """
    out = viewer_dir / "dist" / "viewer.js"
    todo = [(o, s) for o, s in BUNDLES.items() if force or not (viewer_dir / o).exists()]
    if not todo:
        return out
    esbuild = viewer_dir / "node_modules" / ".bin" / "esbuild"
    if not esbuild.exists() or shutil.which("node") is None:
        raise ConfigError(str(viewer_dir / todo[0][0]),
                          "viewer bundle missing; run `npm ci && npm run build` in viewer/ (needs node)")
    for o, s in todo:
        subprocess.run([str(esbuild), s, "--bundle", "--minify", "--format=esm", f"--outfile={o}"],
                       cwd=viewer_dir, check=True, capture_output=True, timeout=120)
    return out


def cesium_dir(viewer_dir: Path = VIEWER_DIR) -> Path | None:
    """Folder with CesiumJS's static build (``dist/cesium`` or the npm package's), or None."""
    for d in (viewer_dir / "dist" / "cesium", viewer_dir / CESIUM_BUILD):
        if (d / "Cesium.js").exists():
            return d
    return None


class _Handler(http.server.SimpleHTTPRequestHandler):
    data_dir: Path = Path(".")
    allowed_hosts: frozenset[str] = frozenset()
    timeout = IDLE_TIMEOUT_S  # socket timeout of each connection (StreamRequestHandler)

    def parse_request(self) -> bool:
        if not super().parse_request():
            return False
        host = (self.headers.get("Host") or "").strip().lower()
        if host not in self.allowed_hosts:
            self.send_error(400, "Host header not allowed")
            return False
        if "\x00" in unquote(self.path) or "\x00" in self.path:
            self.send_error(400, "NUL byte in path")
            return False
        return True

    def list_directory(self, path):  # folders are never listed
        self.send_error(404, "File not found")
        return None

    def translate_path(self, path: str) -> str:
        p = unquote(urlsplit(path).path)
        if p.startswith("/data/"):
            root, rel = self.data_dir, p[len("/data/"):]
        elif p.startswith("/dist/cesium/") and not (VIEWER_DIR / "dist" / "cesium" / "Cesium.js").exists():
            root, rel = VIEWER_DIR / CESIUM_BUILD, p[len("/dist/cesium/"):]
        else:
            root, rel = VIEWER_DIR, p.lstrip("/")
        target = (root / rel).resolve()
        if root.resolve() not in target.parents and target != root.resolve():
            return str(root / "__forbidden__")
        return str(target)

    def send_head(self):
        """A missing ``<tile>.glb`` beside a stored tile (``<tile>/index.json``) is its whole glb."""
        import io

        from farm_pipeline.io.tiles3d import CONTENTS_INDEX, tile_glb_from_contents

        path = Path(self.translate_path(self.path))
        folder = path.with_suffix("")
        if path.suffix == ".glb" and not path.exists() and (folder / CONTENTS_INDEX).is_file():
            try:
                data = tile_glb_from_contents(lambda name: (folder / name).read_bytes())
            except Exception as exc:  # noqa: BLE001 - reported to the client, not a stack trace
                self.send_error(500, f"{folder.name}: {exc}")
                return None
            self.send_response(200)
            self.send_header("Content-Type", "model/gltf-binary")
            self.send_header("Content-Length", str(len(data)))
            self.end_headers()
            return io.BytesIO(data)
        return super().send_head()

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        super().end_headers()

    def log_message(self, fmt, *args):  # quiet
        pass


def _allowed_hosts(host: str, port: int, extra=()) -> frozenset[str]:
    names = set(_LOOPBACK) | {n.strip().lower() for n in extra if n.strip()}
    if host not in ("", "0.0.0.0", "::"):
        names.add(f"[{host}]" if ":" in host and not host.startswith("[") else host.lower())
    out = {f"{n}:{port}" for n in names}
    if port == 80:
        out |= names
    return frozenset(out)


def make_server(data_dir, host: str = "127.0.0.1", port: int = 8123, allow_hosts=(),
                idle_timeout: float = IDLE_TIMEOUT_S) -> http.server.ThreadingHTTPServer:
    """An HTTP server for the viewer with ``data_dir`` under ``/data/`` (port 0: any free port).

    Raises
    ------
    ConfigError
        ``data_dir`` is not a folder, the viewer bundle is missing, or the address is in use.
    """
    data_dir = Path(data_dir)
    if not data_dir.is_dir():
        raise ConfigError(str(data_dir), "data folder does not exist" if not data_dir.exists() else "not a folder")
    ensure_bundle()
    handler = type("Handler", (_Handler,), {"data_dir": data_dir.resolve(), "timeout": idle_timeout})
    try:
        srv = http.server.ThreadingHTTPServer((host, port), functools.partial(handler, directory=str(VIEWER_DIR)))
    except OSError as exc:
        raise ConfigError(f"{host}:{port}", f"cannot listen there ({exc.strerror or exc}); "
                                            "choose another --port or stop the other server") from None
    srv.daemon_threads = True
    handler.allowed_hosts = _allowed_hosts(host, srv.server_address[1], allow_hosts)
    return srv


def serve_in_thread(data_dir, host: str = "127.0.0.1", port: int = 0, **kwargs):
    """Start a server in a daemon thread; returns ``(server, base_url)`` (call ``server.shutdown()``)."""
    srv = make_server(data_dir, host, port, **kwargs)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    return srv, f"http://{host}:{srv.server_address[1]}/"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m farm_pipeline.tools.serve_viewer", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", required=True, help="folder with tile .glb files and/or tileset.json")
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=8123)
    ap.add_argument("--allow-host", action="append", default=[], metavar="NAME",
                    help="another host name the browser may use to reach this server (repeatable)")
    a = ap.parse_args(argv)
    try:
        srv = make_server(a.data, a.host, a.port, allow_hosts=a.allow_host)
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    files = sorted(p.name for p in Path(a.data).iterdir() if p.suffix in (".glb", ".json"))
    base = f"http://{a.host}:{srv.server_address[1]}/"
    print(f"serving viewer at {base}")
    for f in files[:10]:
        key = "tileset" if f.endswith(".json") else "glb"
        print(f"  {base}?{key}=data/{f}")
    try:
        srv.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        srv.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main())

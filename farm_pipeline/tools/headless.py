"""Headless chromium driven over the DevTools protocol (websocket-client), for the viewer test and
the streaming benchmark.

Software WebGL (SwiftShader): ``--disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader``.
Every page error (uncaught exception), console error, failed request and request to a host other
than the served one is collected in :attr:`Chromium.problems`.  The browser runs in its own
process group with a fresh profile and is killed with SIGKILL on :meth:`Chromium.close`.
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import urllib.request
from pathlib import Path

__all__ = ["CHROMIUM", "FLAGS", "Chromium"]

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", "--disable-extensions", "--mute-audio"]


class Chromium:
    """One headless chromium with one page; ``allowed_prefixes``: URLs the page may request;
    ``reply_timeout``: seconds a protocol call may wait (a software-GL frame blocks the page for long)."""

    def __init__(self, window=(1000, 700), allowed_prefixes=("data:", "blob:", "about:"), reply_timeout: float = 600.0):
        import websocket  # websocket-client

        if CHROMIUM is None:
            raise RuntimeError("chromium not installed")
        self.allowed = tuple(allowed_prefixes)
        self.problems: list[str] = []
        self.console: list[str] = []
        self.requests: list[str] = []
        self._userdir = tempfile.mkdtemp(prefix="farm-chromium-")
        self.proc = subprocess.Popen([CHROMIUM, *FLAGS, f"--window-size={window[0]},{window[1]}",
                                      f"--user-data-dir={self._userdir}", "--remote-debugging-address=127.0.0.1",
                                      "--remote-debugging-port=0", "about:blank"],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            portfile = Path(self._userdir) / "DevToolsActivePort"
            deadline = time.monotonic() + 60
            while not (portfile.exists() and portfile.read_text().strip()) and time.monotonic() < deadline:
                if self.proc.poll() is not None:
                    raise RuntimeError(f"chromium exited with {self.proc.returncode}")
                time.sleep(0.2)
            port = int(portfile.read_text().split()[0])
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=20) as r:
                page = next(t for t in json.load(r) if t["type"] == "page")
            self.ws = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=reply_timeout, suppress_origin=True)
            self._id = 0
            for domain in ("Page", "Runtime", "Network", "Log"):
                self.call(f"{domain}.enable")
        except BaseException:
            self.close()
            raise

    # ------------------------------------------------------------------ protocol
    def _event(self, msg: dict) -> None:
        m, p = msg.get("method"), msg.get("params", {})
        if m == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            self.problems.append(f"page error: {d.get('exception', {}).get('description') or d.get('text')}")
        elif m == "Runtime.consoleAPICalled":
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
            self.console.append(f"{p.get('type')}: {text}")
            if p.get("type") == "error" or (p.get("type") == "warning" and text.startswith("tile failed")):
                self.problems.append(f"console {p.get('type')}: {text[:500]}")
        elif m == "Log.entryAdded":
            e = p.get("entry", {})
            if e.get("level") == "error":
                self.problems.append(f"log error: {e.get('text', '')[:300]} {e.get('url', '')}")
        elif m == "Network.requestWillBeSent":
            url = p.get("request", {}).get("url", "")
            self.requests.append(url)
            if not url.startswith(self.allowed):
                self.problems.append(f"request outside the served origin: {url[:200]}")
        elif m == "Network.loadingFailed":
            if not p.get("canceled"):
                self.problems.append(f"request failed: {p.get('errorText')} ({p.get('requestId')})")
        elif m == "Network.responseReceived":
            r = p.get("response", {})
            if r.get("status", 200) >= 400:
                self.problems.append(f"HTTP {r.get('status')}: {r.get('url', '')[:200]}")

    def call(self, method: str, **params):
        self._id += 1
        self.ws.send(json.dumps({"id": self._id, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == self._id:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg["result"]
            if "method" in msg:
                self._event(msg)

    def js(self, expr: str):
        r = self.call("Runtime.evaluate", expression=expr, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expr[:80]}: {r['exceptionDetails'].get('text')}")
        return r["result"].get("value")

    def goto(self, url: str) -> float:
        """Navigate; returns the monotonic time the navigation was sent."""
        t = time.monotonic()
        self.call("Page.navigate", url=url)
        return t

    def heap_mb(self) -> tuple[float, float]:
        """(used JS heap, used heap + array buffer backing stores) of the page's main isolate, MB."""
        h = self.call("Runtime.getHeapUsage")
        return h["usedSize"] / 1e6, (h["usedSize"] + h.get("backingStorageSize", 0)) / 1e6

    def wait_for(self, expr: str, timeout: float = 120.0, poll: float = 0.25, on_poll=None):
        """Poll ``expr`` until truthy; returns its value (raises TimeoutError with the page state)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            v = self.js(expr)
            if on_poll is not None:
                on_poll()
            if v:
                return v
            time.sleep(poll)
        raise TimeoutError(f"timed out after {timeout:.0f} s waiting for {expr!r}; title "
                           f"{self.js('document.title')!r}; problems {self.problems[:5]}; console {self.console[-5:]}")

    def screenshot(self, path: Path) -> Path:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"]))
        return path

    def cpu_seconds(self) -> float:
        """CPU time (user + system, s) of the browser's processes so far: every live process of its
        process group, with the children they reaped (Linux ``/proc``; 0 elsewhere)."""
        tick = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
        total = 0
        for st in Path("/proc").glob("[0-9]*/stat"):
            try:
                f = st.read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(f[2]) == self.proc.pid:  # pgrp (fields after the command name: state ppid pgrp ...)
                total += sum(int(v) for v in f[11:15])  # utime stime cutime cstime
        return total / tick

    def close(self) -> None:
        try:
            if getattr(self, "ws", None) is not None:
                self.ws.close()
        except Exception:  # noqa: BLE001
            pass
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except (ProcessLookupError, AttributeError):
            pass
        try:
            self.proc.wait(timeout=15)
        except Exception:  # noqa: BLE001
            pass
        shutil.rmtree(self._userdir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

"""The one atomic file writer of the project: a temporary file beside the target, then a rename.

Every artifact, cache entry, edits file and synthetic-region file is written through
:func:`atomic_path` (or :func:`write_bytes_atomic` / :func:`write_text_atomic`), so that

* a crash never leaves a half-written file under the final name (``os.replace`` is atomic
  on one filesystem, and the temporary file lives in the destination folder);
* concurrent writers of the same file never disturb each other: each one writes its own
  temporary file, named ``.<name>.<host>.<pid>.<random><suffix>`` (hidden), and the last
  rename wins with a whole file;
* the file gets the permissions of an ordinary new file (``0o666`` minus the process umask,
  so 0644 under umask 022), or, with ``keep_mode=True``, the mode of the file it replaces;
* temporaries left by a writer that died before its rename are removed by the next writer of
  that file, but only when they are provably stale: their owning process is dead on this host,
  or (for a writer on another host, or an unparseable name) they are older than
  :data:`STALE_AGE_S`.  A live writer's temporary file is never removed.
"""

from __future__ import annotations

import contextlib
import errno
import glob
import os
import re
import secrets
import socket
import stat
import shutil
import time
from pathlib import Path

__all__ = ["atomic_path", "write_bytes_atomic", "write_text_atomic", "clean_stale_temps", "temp_name", "STALE_AGE_S"]

#: A temporary file of a writer on another host (or of unknown owner) older than this is stale.
STALE_AGE_S = 3600.0


def _host_tag() -> str:
    return re.sub(r"[^A-Za-z0-9-]", "-", socket.gethostname())[:24] or "host"


def temp_name(final_name: str, suffix: str) -> str:
    """A hidden temporary name for ``final_name`` unique to this writer (host, pid, random)."""
    return f".{final_name}.{_host_tag()}.{os.getpid()}.{secrets.token_hex(6)}{suffix}"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, owned by another user
        return True
    except OSError:
        return True
    return True


def _is_stale(tmp: Path, final_name: str, now: float) -> bool:
    rest = tmp.name[len(final_name) + 2:]  # after ".<final_name>."
    m = re.match(r"(?P<host>[A-Za-z0-9-]+)\.(?P<pid>\d+)\.[0-9a-f]{12}", rest)
    if m and m["host"] == _host_tag():
        return not _pid_alive(int(m["pid"]))
    try:
        age = now - tmp.lstat().st_mtime
    except FileNotFoundError:
        return False
    return age > STALE_AGE_S


def clean_stale_temps(path: str | os.PathLike) -> int:
    """Remove stale temporary files (or folders) of earlier writers of ``path`` (see module docstring).

    Returns how many were removed.
    """
    path = Path(path)
    now = time.time()
    n = 0
    for tmp in path.parent.glob(f".{glob.escape(path.name)}.*"):
        if _is_stale(tmp, path.name, now):
            with contextlib.suppress(FileNotFoundError):
                if tmp.is_dir() and not tmp.is_symlink():  # a folder written whole (resources/io.py)
                    shutil.rmtree(tmp)
                else:
                    tmp.unlink()
                n += 1
    return n


def _create_exclusive(folder: Path, final_name: str, suffix: str, mode: int) -> Path:
    for _ in range(100):
        tmp = folder / temp_name(final_name, suffix)
        try:
            # os.open applies the umask to ``mode``, exactly as for an ordinary new file
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0), mode)
        except FileExistsError:
            continue
        os.close(fd)
        return tmp
    raise FileExistsError(errno.EEXIST, "no free temporary file name", str(folder / final_name))


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike, suffix: str | None = None, keep_mode: bool = False):
    """Yield a fresh temporary path beside ``path``; rename it onto ``path`` on success.

    The temporary file exists (empty) when the block starts, with the mode of an ordinary
    new file (``0o666 & ~umask``); with ``keep_mode`` and an existing ``path``, with that
    file's mode instead.  On any exception (or ``KeyboardInterrupt``) the temporary file is
    removed and ``path`` is untouched.  ``suffix`` is the temporary file's ending (default
    ``<path suffix>.tmp``), for writers that choose a format by extension.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    clean_stale_temps(path)
    old_mode = None
    if keep_mode:
        with contextlib.suppress(FileNotFoundError):
            old_mode = stat.S_IMODE(os.stat(path).st_mode)
    tmp = _create_exclusive(path.parent, path.name, suffix if suffix is not None else path.suffix + ".tmp", 0o666)
    try:
        if old_mode is not None:
            os.chmod(tmp, old_mode)
        yield tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def write_bytes_atomic(path: str | os.PathLike, data: bytes, keep_mode: bool = False) -> Path:
    """Write ``data`` to ``path`` atomically (see :func:`atomic_path`)."""
    with atomic_path(path, keep_mode=keep_mode) as tmp:
        with open(tmp, "wb") as f:
            f.write(data)
    return Path(path)


def write_text_atomic(path: str | os.PathLike, text: str, keep_mode: bool = False) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically (see :func:`atomic_path`)."""
    return write_bytes_atomic(path, text.encode("utf-8"), keep_mode=keep_mode)

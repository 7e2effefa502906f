"""A verified on-disk cache of numpy arrays, for tables that are slow to compute.

The carving tables of a rig (paper section 2.1: which tiles of every image a
block of voxels projects into, how many cameras see each voxel) take seconds
to compute and are the same for every frame and every run on that rig, pitch
and box. :func:`load_arrays` and :func:`store_arrays` keep them in one file
per key under the user's cache directory (:func:`cache_dir`):

* the file name is the SHA-256 of the key (bytes naming everything the arrays
  depend on), and the file stores the key itself, which must match exactly;
* the arrays' bytes carry a SHA-256 that must match; the file is written
  atomically (:mod:`volcap.io.atomic`), so a reader never sees half of one;
* it is an uncompressed ``.npz`` read with ``allow_pickle=False``: loading it
  constructs numeric arrays only, it cannot execute code.

A file that does not verify (damaged, truncated, another version, another
key) is ignored and overwritten; a cache directory that cannot be written is
no error (the arrays are then computed every time). Safe to delete at any time.

Every change to the code that computes the tables changes the keys, so old
files would pile up (the fine carving tables of one 2 cm studio are about
37 MB). The directory is therefore kept under a size cap, least recently used
files first (:func:`prune`, run after each store; a hit refreshes a file's
modification time): ``$VOLCAP_CACHE_MAX_MB`` mebibytes, default 1024.
"""

from __future__ import annotations

import hashlib
import io
import os
import re
import zipfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from volcap.io.atomic import atomic_write_bytes

__all__ = ["CACHE_ENV", "CACHE_MAX_ENV", "cache_dir", "load_arrays", "prune", "store_arrays"]

#: Environment variable naming the cache directory; empty or ``off`` disables the cache.
CACHE_ENV = "VOLCAP_CACHE_DIR"
#: Environment variable capping each cache directory's size, in mebibytes.
CACHE_MAX_ENV = "VOLCAP_CACHE_MAX_MB"
#: The default cap (MiB): room for the tables of many rigs and code versions.
DEFAULT_MAX_MB = 1024
_VERSION = b"volcap-array-cache 1\n"
#: Only files named as :func:`_path` names them are the cache's to remove.
_ENTRY = re.compile(r"[0-9a-f]{32}\.npz")


def cache_dir(kind: str) -> Path | None:
    """The directory for cache files of ``kind``, or None when caching is off.

    ``$VOLCAP_CACHE_DIR/<kind>`` when that variable is set (empty or ``off``:
    no cache), else ``$XDG_CACHE_HOME/volcap/<kind>``, else
    ``~/.cache/volcap/<kind>``.
    """
    env = os.environ.get(CACHE_ENV)
    if env is not None:
        return None if env.strip().lower() in ("", "off", "0", "no") else Path(env) / kind
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "volcap" / kind


def _digest(arrays: Mapping[str, np.ndarray]) -> bytes:
    h = hashlib.sha256()
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(f"{name}\0{a.dtype.str}\0{a.shape}\n".encode())
        h.update(a.tobytes())
    return np.frombuffer(h.digest(), np.uint8)


def _path(directory: Path, key: bytes) -> Path:
    return directory / f"{hashlib.sha256(_VERSION + key).hexdigest()[:32]}.npz"


def load_arrays(directory: Path | None, key: bytes) -> dict | None:
    """The arrays stored under ``key``, or None if absent or not verified.

    Parameters
    ----------
    directory : Path or None
        Cache directory (:func:`cache_dir`); None = no cache.
    key : bytes
        Everything the arrays depend on (e.g. camera parameters, pitch, box).

    Returns
    -------
    dict of str to numpy.ndarray, or None
    """
    if directory is None:
        return None
    path = _path(directory, key)
    try:
        with np.load(path, allow_pickle=False) as z:
            data = {name: z[name] for name in z.files}
    except (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile):
        return None
    stored_key, check = data.pop("__key__", None), data.pop("__sha256__", None)
    if stored_key is None or check is None or stored_key.tobytes() != _VERSION + key:
        return None
    if not np.array_equal(check, _digest(data)):
        return None
    try:
        os.utime(path)      # recently used: the last to be pruned
    except OSError:
        pass
    return data


def store_arrays(directory: Path | None, key: bytes, arrays: Mapping[str, np.ndarray]) -> bool:
    """Store ``arrays`` under ``key`` atomically; False if the cache could not be written."""
    if directory is None:
        return False
    buf = io.BytesIO()
    np.savez(buf, __key__=np.frombuffer(_VERSION + key, np.uint8),
             __sha256__=_digest(arrays), **arrays)
    path = _path(directory, key)
    try:
        directory.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(path, buf.getvalue())
    except OSError:
        return False
    prune(directory, _max_bytes(), keep=path)
    return True


def _max_bytes() -> int:
    raw = os.environ.get(CACHE_MAX_ENV, "").strip()
    try:
        mb = float(raw) if raw else DEFAULT_MAX_MB
    except ValueError:
        mb = DEFAULT_MAX_MB         # a cache setting is no reason to stop a capture
    return max(0, int(mb * (1 << 20)))


def prune(directory: Path | None, max_bytes: int, keep: Path | None = None) -> list[Path]:
    """Remove the least recently used cache files until the rest fit in ``max_bytes``.

    Parameters
    ----------
    directory : Path or None
        Cache directory (:func:`cache_dir`); None = nothing to do.
    max_bytes : int
        Size the directory's cache files may take together, in bytes.
    keep : Path, optional
        A file never removed (the one just stored), even when it alone is larger.

    Returns
    -------
    list of Path
        The files removed, oldest first. Files another process removed first, and
        files that are not cache entries (temporary files of a write in progress,
        anything else in the directory), are left alone.
    """
    if directory is None:
        return []
    entries = []
    try:
        with os.scandir(directory) as it:
            for e in it:
                if _ENTRY.fullmatch(e.name):
                    try:
                        st = e.stat()
                    except OSError:
                        continue
                    entries.append((st.st_mtime_ns, e.name, st.st_size))
    except OSError:
        return []
    total = sum(size for _, _, size in entries)
    removed = []
    for _, name, size in sorted(entries):
        if total <= max_bytes:
            break
        path = Path(directory) / name
        if keep is not None and path == Path(keep):
            continue
        try:
            path.unlink()
        except FileNotFoundError:
            pass                    # another process pruned it first
        except OSError:
            continue
        else:
            removed.append(path)
        total -= size
    return removed

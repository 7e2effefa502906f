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
"""

from __future__ import annotations

import hashlib
import io
import os
import zipfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from volcap.io.atomic import atomic_write_bytes

__all__ = ["CACHE_ENV", "cache_dir", "load_arrays", "store_arrays"]

#: Environment variable naming the cache directory; empty or ``off`` disables the cache.
CACHE_ENV = "VOLCAP_CACHE_DIR"
_VERSION = b"volcap-array-cache 1\n"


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
    try:
        with np.load(_path(directory, key), allow_pickle=False) as z:
            data = {name: z[name] for name in z.files}
    except (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile):
        return None
    stored_key, check = data.pop("__key__", None), data.pop("__sha256__", None)
    if stored_key is None or check is None or stored_key.tobytes() != _VERSION + key:
        return None
    if not np.array_equal(check, _digest(data)):
        return None
    return data


def store_arrays(directory: Path | None, key: bytes, arrays: Mapping[str, np.ndarray]) -> bool:
    """Store ``arrays`` under ``key`` atomically; False if the cache could not be written."""
    if directory is None:
        return False
    buf = io.BytesIO()
    np.savez(buf, __key__=np.frombuffer(_VERSION + key, np.uint8),
             __sha256__=_digest(arrays), **arrays)
    try:
        directory.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(_path(directory, key), buf.getvalue())
    except OSError:
        return False
    return True

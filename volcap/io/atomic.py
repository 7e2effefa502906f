"""Atomic file writes: write to a temporary file beside the target, fsync, rename.

A reader (or a crash) therefore sees either the old file or the new one, never a
half-written file. Used for every database, queue and result write: the MGDB
(section 2.3.2b), rigs and captures (2.1), RESULT.json and reports (3).

The temporary file gets the mode an ordinary ``open(path, "w")`` would give
(``0o666`` less the umask) or, when it replaces a file, that file's mode, so an
atomic write never makes a file private (or public) behind the user's back.
"""

from __future__ import annotations

import contextlib
import errno
import os
import secrets
import stat
from pathlib import Path

__all__ = ["atomic_open", "atomic_write_text", "atomic_write_bytes", "fsync_dir", "save_figure"]

#: Attempts at a fresh temporary name before giving up (names are 64 random bits).
_TMP_ATTEMPTS = 100


def fsync_dir(directory: Path) -> None:
    """Flush a directory entry (a rename or unlink in it) to disk; best effort."""
    with contextlib.suppress(OSError):
        fd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def _create_temp(path: Path) -> tuple[int, Path]:
    """Create ``.NAME.XXXX.tmp`` beside ``path``; the kernel applies the umask to 0o666."""
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0)
    for _ in range(_TMP_ATTEMPTS):
        tmp = path.parent / f".{path.name}.{secrets.token_hex(8)}.tmp"
        try:
            return os.open(tmp, flags, 0o666), tmp
        except FileExistsError:
            continue
    raise FileExistsError(errno.EEXIST, "no free temporary file name", str(path.parent))


@contextlib.contextmanager
def atomic_open(path: str | os.PathLike, mode: str = "w", encoding: str | None = "utf-8"):
    """Open a temporary file that replaces ``path`` atomically when the block exits.

    If the block raises, the temporary file is removed and ``path`` is untouched.
    A new file gets ``0o666 & ~umask``; a replaced file keeps its permission bits.

    Raises
    ------
    IsADirectoryError
        ``path`` is an existing directory (the error names ``path``).
    """
    path = Path(path)
    if path.is_dir():
        raise IsADirectoryError(errno.EISDIR, "is a directory, expected a file name", str(path))
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        keep_mode = stat.S_IMODE(os.stat(path).st_mode)
    except FileNotFoundError:
        keep_mode = None
    fd, tmp = _create_temp(path)
    binary = "b" in mode
    try:
        if keep_mode is not None:
            os.fchmod(fd, keep_mode)
        with os.fdopen(fd, mode, encoding=None if binary else encoding) as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
        fsync_dir(path.parent)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Replace ``path`` with ``text`` atomically.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     target = Path(tmp) / "note.txt"
    ...     atomic_write_text(target, "first")
    ...     atomic_write_text(target, "second")
    ...     print(target.read_text())
    ...     print(sorted(p.name for p in Path(tmp).iterdir()))  # no temporary file left
    second
    ['note.txt']
    """
    with atomic_open(path, "w") as fh:
        fh.write(text)


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Replace ``path`` with ``data`` atomically."""
    with atomic_open(path, "wb", encoding=None) as fh:
        fh.write(data)


def save_figure(fig, path) -> Path:
    """Write a matplotlib figure as PNG atomically (temporary file, fsync, rename).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : str or Path

    Returns
    -------
    Path
        ``path``.
    """
    out = Path(path)
    with atomic_open(out, "wb", encoding=None) as fh:
        fig.savefig(fh, format="png")
    return out

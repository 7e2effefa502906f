"""Advisory lock on an MGDB directory, so that two writers cannot interleave.

Database maintenance around paper section 2.3.2b: ``mgdb generate``, ``mgdb review``
and the other writers of :mod:`volcap.mgdb.database` take it; matching only reads.

The lock is ``fcntl.flock`` on ``DB/.mgdb.lock``; the file holds who took it
(pid, host, user, role, time) so that a second writer or reviewer is told
*who* holds it instead of silently corrupting the database. The kernel drops an
``flock`` when its holder dies (even on SIGKILL), so a lock file left behind by a
dead process is simply taken over; its stale contents are overwritten.

Locks are re-entrant within one process: the review app holds the lock for
its whole session and :func:`volcap.mgdb.database.write_graph` takes it again around each
write.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import getpass
import json
import os
import socket
import threading
import time
from datetime import datetime, timezone
from pathlib import Path

from volcap.errors import VolcapError

__all__ = ["LOCK_NAME", "DatabaseLocked", "DatabaseLock", "database_lock", "lock_holder"]

LOCK_NAME = ".mgdb.lock"

# realpath of the DB directory -> [fd, depth]; flock is per open file description,
# so a second open() in the same process would conflict with our own lock.
_HELD: dict[str, list] = {}
_GUARD = threading.RLock()


class DatabaseLocked(VolcapError):
    """Another process holds the database lock (message is one line)."""


def _user() -> str:
    try:
        return getpass.getuser()
    except Exception:  # no passwd entry in some containers
        return str(os.getuid())


def lock_holder(db_path: str | os.PathLike) -> dict | None:
    """Return the holder record written in the lock file, or None if unreadable."""
    try:
        text = (Path(db_path) / LOCK_NAME).read_text(encoding="utf-8")
        info = json.loads(text)
        return info if isinstance(info, dict) else None
    except (OSError, ValueError):
        return None


def _message(db_path: Path, info: dict | None) -> str:
    if not info:
        return f"database {db_path} is locked by another process"
    role = info.get("role", "writer")
    who = info.get("reviewer") or info.get("user", "?")
    return (f"database {db_path} is locked by {role} {who} (pid {info.get('pid', '?')}"
            f" on {info.get('host', '?')}) since {info.get('since', '?')}")


class DatabaseLock:
    """Exclusive advisory lock on one database directory.

    Parameters
    ----------
    db_path : path
        The database directory (it must exist).
    role : str
        Shown to whoever is refused: ``"writer"`` or ``"reviewer"``.
    reviewer : str, optional
        The reviewer's name, shown in the refusal message.
    timeout : float
        Seconds to keep retrying before giving up (0: fail at once).
    """

    def __init__(self, db_path, role: str = "writer", reviewer: str | None = None,
                 timeout: float = 0.0):
        self.db_path = Path(db_path)
        self.role = role
        self.reviewer = reviewer
        self.timeout = float(timeout)
        self._key: str | None = None

    def acquire(self) -> "DatabaseLock":
        if not self.db_path.is_dir():
            raise VolcapError(f"{self.db_path}: not a database directory")
        key = os.path.realpath(self.db_path)
        with _GUARD:
            held = _HELD.get(key)
            if held is not None:
                held[1] += 1
                self._key = key
                return self
            fd = os.open(self.db_path / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
            deadline = time.monotonic() + self.timeout
            while True:
                try:
                    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                    break
                except OSError as exc:
                    if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                        os.close(fd)
                        raise
                    if time.monotonic() >= deadline:
                        os.close(fd)
                        raise DatabaseLocked(_message(self.db_path, lock_holder(self.db_path))) from None
                    time.sleep(0.05)
            # We own it now; whatever the file says is from a dead holder: overwrite.
            info = {"pid": os.getpid(), "host": socket.gethostname(), "user": _user(),
                    "role": self.role, "reviewer": self.reviewer,
                    "since": datetime.now(timezone.utc).isoformat(timespec="seconds")}
            data = (json.dumps(info) + "\n").encode()
            os.ftruncate(fd, 0)
            os.pwrite(fd, data, 0)
            with contextlib.suppress(OSError):
                os.fsync(fd)
            _HELD[key] = [fd, 1]
            self._key = key
            return self

    def release(self) -> None:
        if self._key is None:
            return
        with _GUARD:
            held = _HELD.get(self._key)
            self._key, key = None, self._key
            if held is None:
                return
            held[1] -= 1
            if held[1] > 0:
                return
            del _HELD[key]
            fd = held[0]
            with contextlib.suppress(OSError):
                os.ftruncate(fd, 0)
            fcntl.flock(fd, fcntl.LOCK_UN)
            os.close(fd)

    @property
    def held(self) -> bool:
        return self._key is not None

    def __enter__(self) -> "DatabaseLock":
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()


def database_lock(db_path, role: str = "writer", reviewer: str | None = None,
                  timeout: float = 0.0) -> DatabaseLock:
    """Context manager taking the lock of ``db_path`` (see :class:`DatabaseLock`)."""
    return DatabaseLock(db_path, role=role, reviewer=reviewer, timeout=timeout)

"""Advisory locks on a directory, so that two writers cannot interleave.

Database maintenance around paper section 2.3.2b: ``mgdb generate``, ``mgdb review``
and the other writers of :mod:`volcap.mgdb.database` take it; matching only reads.

A lock is ``fcntl.flock`` on a lock file in the directory (``DB/.mgdb.lock`` for
a database); the file holds who took it (pid, host, user, role, command, time)
so that a second writer or reviewer is told *who* holds it instead of silently
corrupting the data. The kernel drops an ``flock`` when its holder dies (even
on SIGKILL), so a lock file left behind by a dead process is simply taken over;
its stale contents are overwritten. The lock file descriptor is not inherited
by child processes (Python opens files non-inheritable), so worker processes
never keep a lock alive after their parent died.

Locks are re-entrant within one process: ``mgdb generate`` and the review app
hold the lock for their whole run and :func:`volcap.mgdb.database.write_graph`
takes it again around each write.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import getpass
import json
import os
import shlex
import socket
import sys
import threading
import time
from collections.abc import Callable
from datetime import datetime, timezone
from pathlib import Path

from volcap.errors import VolcapError

__all__ = ["LOCK_NAME", "LockHeld", "DatabaseLocked", "DirectoryLock", "DatabaseLock",
           "database_lock", "lock_holder", "holder_message"]

LOCK_NAME = ".mgdb.lock"

#: Longest command line recorded in a lock file (characters); longer ones are cut.
MAX_COMMAND_CHARS = 300
#: Seconds between two attempts while waiting for a held lock.
RETRY_SECONDS = 0.05

# realpath of the lock file -> [fd, depth]; flock is per open file description,
# so a second open() in the same process would conflict with our own lock.
_HELD: dict[str, list] = {}
_GUARD = threading.RLock()


class LockHeld(VolcapError):
    """Another process holds a directory lock (message is one line naming the holder)."""


class DatabaseLocked(LockHeld):
    """Another process holds the database lock (message is one line)."""


def _user() -> str:
    try:
        return getpass.getuser()
    except Exception:  # no passwd entry in some containers
        return str(os.getuid())


def _command() -> str:
    """This process's command line, as a user would recognise it."""
    argv = list(sys.argv) or ["python"]
    spec = getattr(sys.modules.get("__main__"), "__spec__", None)
    script = Path(argv[0]).name
    if spec is not None and spec.name and script in ("__main__.py", f"{spec.name.rsplit('.', 1)[-1]}.py"):
        head = ["python", "-m", spec.name.removesuffix(".__main__")]
    else:
        head = [Path(argv[0]).name]
    text = shlex.join(head + argv[1:])
    return text if len(text) <= MAX_COMMAND_CHARS else text[:MAX_COMMAND_CHARS - 3] + "..."


def lock_holder(directory: str | os.PathLike, lock_name: str = LOCK_NAME) -> dict | None:
    """Return the holder record written in the lock file, or None if unreadable."""
    try:
        text = (Path(directory) / lock_name).read_text(encoding="utf-8")
        info = json.loads(text)
        return info if isinstance(info, dict) else None
    except (OSError, ValueError):
        return None


def holder_message(kind: str, directory, info: dict | None) -> str:
    """One line saying who holds the lock of ``directory`` (a ``kind``: database, queue)."""
    if not info:
        return f"{kind} {directory} is locked by another process"
    role = info.get("role", "writer")
    who = info.get("reviewer") or info.get("user", "?")
    cmd = f", running {info['command']!r}" if info.get("command") else ""
    return (f"{kind} {directory} is locked by {role} {who} (pid {info.get('pid', '?')}"
            f" on {info.get('host', '?')}{cmd}) since {info.get('since', '?')}")


class DirectoryLock:
    """Exclusive advisory lock on one directory, re-entrant within a process.

    Parameters
    ----------
    directory : path
        The locked directory (it must exist).
    role : str
        Shown to whoever is refused: ``"writer"`` or ``"reviewer"``.
    reviewer : str, optional
        The reviewer's name, shown in the refusal message.
    timeout : float
        Seconds to keep retrying before giving up (0: fail at once; ``inf``: wait).
    on_wait : callable, optional
        Called once with the holder message when the lock is held and we start waiting.

    Subclasses set ``kind`` (the word in messages), ``lock_name`` (the lock file
    in the directory) and ``error`` (the :class:`LockHeld` subclass raised).
    """

    kind = "directory"
    lock_name = ".lock"
    error: type[LockHeld] = LockHeld

    def __init__(self, directory, role: str = "writer", reviewer: str | None = None,
                 timeout: float = 0.0, on_wait: Callable[[str], None] | None = None):
        self.directory = Path(directory)
        self.role = role
        self.reviewer = reviewer
        self.timeout = float(timeout)
        self.on_wait = on_wait
        self._key: str | None = None

    def _refusal(self) -> str:
        return holder_message(self.kind, self.directory, lock_holder(self.directory, self.lock_name))

    def acquire(self) -> "DirectoryLock":
        if not self.directory.is_dir():
            raise VolcapError(f"{self.directory}: not a {self.kind} directory")
        path = self.directory / self.lock_name
        key = os.path.realpath(path)
        with _GUARD:
            held = _HELD.get(key)
            if held is not None:
                held[1] += 1
                self._key = key
                return self
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
            deadline = time.monotonic() + self.timeout
            told = False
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
                        raise self.error(self._refusal()) from None
                    if not told and self.on_wait is not None:
                        self.on_wait(self._refusal())
                    told = True
                    time.sleep(RETRY_SECONDS)
            # We own it now; whatever the file says is from a dead holder: overwrite.
            info = {"pid": os.getpid(), "host": socket.gethostname(), "user": _user(),
                    "role": self.role, "reviewer": self.reviewer, "command": _command(),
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

    def __enter__(self) -> "DirectoryLock":
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()


class DatabaseLock(DirectoryLock):
    """The lock of one database directory (``DB/.mgdb.lock``); see :class:`DirectoryLock`."""

    kind = "database"
    lock_name = LOCK_NAME
    error = DatabaseLocked

    @property
    def db_path(self) -> Path:
        return self.directory


def database_lock(db_path, role: str = "writer", reviewer: str | None = None,
                  timeout: float = 0.0, on_wait: Callable[[str], None] | None = None
                  ) -> DatabaseLock:
    """Context manager taking the lock of ``db_path`` (see :class:`DatabaseLock`)."""
    return DatabaseLock(db_path, role=role, reviewer=reviewer, timeout=timeout, on_wait=on_wait)

"""Independent work items (frames, poses) in worker processes or on a Dask cluster.

The paper estimates every frame on its own (section 2: carving, thinning, matching
and joints need nothing from the previous frame), so frames can be spread over
processes or machines and the results put back in frame order. :func:`imap` is the
one loop that does it, locally (``jobs`` spawned processes) or on an existing
cluster (``executor="dask://HOST:PORT"``); :func:`worker_cached` keeps what a worker
builds once (the database, the carving set-up) for every later item it gets.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import sys
import threading
from collections.abc import Callable, Hashable, Iterable, Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from functools import partial
from typing import Any, TypeVar

from volcap.errors import VolcapError

__all__ = ["imap", "run_in_order", "parse_executor", "worker_cached", "available_cores",
           "ExecutorError"]

T = TypeVar("T")
R = TypeVar("R")

#: Seconds to wait for a Dask scheduler before giving up with a clear error.
CONNECT_TIMEOUT_S = 10.0

# One cache per thread: a Dask worker may run several tasks at once in threads, and a
# pipeline (its carver's scratch arrays) is not shared between concurrent calls.
_LOCAL = threading.local()


class ExecutorError(VolcapError):
    """A bad ``--executor`` address or a cluster that cannot be reached."""


def available_cores() -> int:
    """CPU cores this process may run on (its affinity mask, else ``os.cpu_count``)."""
    if hasattr(os, "sched_getaffinity"):
        return max(1, len(os.sched_getaffinity(0)))
    return max(1, os.cpu_count() or 1)


def parse_executor(spec: str) -> str:
    """The scheduler address of an ``--executor`` spec.

    Parameters
    ----------
    spec : str
        ``dask://HOST:PORT`` (a ``tcp://`` scheduler) or ``dask://tcp://HOST:PORT``
        (any Dask protocol spelt out).

    Returns
    -------
    str
        The address for :class:`distributed.Client`, e.g. ``tcp://HOST:PORT``.

    Raises
    ------
    ExecutorError
        Anything else.
    """
    spec = str(spec).strip()
    if not spec.startswith("dask://") or len(spec) == len("dask://"):
        raise ExecutorError(f"--executor: expected dask://HOST:PORT, got {spec!r}")
    address = spec[len("dask://"):]
    return address if "://" in address else "tcp://" + address


def worker_cached(key: Hashable, build: Callable[[], T]) -> T:
    """``build()`` once per worker (process or Dask worker thread) and key; then the same object.

    Parameters
    ----------
    key : hashable
        What the object depends on (e.g. the database path and the pipeline
        configuration); a new key builds a new object.
    build : callable
        Makes the object (e.g. loads the database through its index).

    Returns
    -------
    object
        The cached object.
    """
    cache = getattr(_LOCAL, "cache", None)
    if cache is None:
        cache = _LOCAL.cache = {}
    if key not in cache:
        # one entry per worker: a long-lived Dask worker fed several captures keeps
        # only the latest, not every database it ever loaded
        cache.clear()
        cache[key] = build()
    return cache[key]


def _indexed(fn: Callable[[T], R], pair: tuple[int, T]) -> tuple[int, R]:
    i, item = pair
    return i, fn(item)


def imap(fn: Callable[[T], R], items: Iterable[T], *, jobs: int = 1, executor: str | None = None,
         max_tasks_per_child: int | None = None) -> Iterator[tuple[int, R]]:
    """``(index, fn(item))`` for every item, in completion order.

    Parameters
    ----------
    fn : callable
        A module-level function (or a :func:`functools.partial` of one) so that
        worker processes can import it; it must not depend on the parent's state.
    items : iterable
        Picklable work items.
    jobs : int
        Local worker processes (``spawn``ed: forking a process that holds numba's
        thread pool or a GL context can hang). ``1`` runs in this process, in order.
    executor : str, optional
        ``dask://HOST:PORT``: run on that Dask scheduler's workers instead (``jobs``
        is then ignored). The workers need this package installed and the
        item's files (capture, database) at the same paths.
    max_tasks_per_child : int, optional
        Local processes are replaced after this many items (a leaking renderer);
        with it, even ``jobs=1`` runs in a worker process.

    Yields
    ------
    (int, object)
        The item's position in ``items`` and its result.

    Raises
    ------
    ExecutorError
        A bad executor address or an unreachable scheduler.
    """
    items = list(items)
    if executor:
        yield from _dask_imap(fn, items, parse_executor(executor))
        return
    jobs = min(jobs, len(items))
    if jobs <= 1 and (max_tasks_per_child is None or len(items) <= max_tasks_per_child):
        for i, item in enumerate(items):
            yield i, fn(item)
        return
    if max_tasks_per_child is None:
        yield from _process_imap(fn, items, jobs)
        return
    # multiprocessing.Pool, not ProcessPoolExecutor(max_tasks_per_child=...), which
    # deadlocks on Python 3.11 once a worker retires (https://github.com/python/cpython/issues/115634).
    with mp.get_context("spawn").Pool(max(1, jobs), maxtasksperchild=max_tasks_per_child) as pool:
        yield from pool.imap_unordered(partial(_indexed, fn), enumerate(items), chunksize=1)


def _init_worker(threads: int) -> None:
    # one compiled-kernel thread per core in all: N workers with a full numba pool
    # each would oversubscribe the cores the workers already share out
    os.environ["NUMBA_NUM_THREADS"] = str(threads)
    numba = sys.modules.get("numba")
    if numba is not None:
        numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))


def _process_imap(fn: Callable[[T], R], items: list[T], jobs: int) -> Iterator[tuple[int, R]]:
    # ProcessPoolExecutor, not Pool: a worker that dies (killed, out of memory, or a
    # script without a __main__ guard re-running itself in the spawned child) breaks
    # the pool with an error instead of being replaced while the caller waits forever.
    threads = max(1, available_cores() // jobs)
    ex = ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("spawn"),
                             initializer=_init_worker, initargs=(threads,))
    try:
        futures = {ex.submit(fn, item): i for i, item in enumerate(items)}
        for fut in as_completed(futures):
            yield futures[fut], fut.result()
    except BrokenProcessPool as exc:
        raise ExecutorError(f"a worker process stopped ({exc}); a script that runs frames in "
                            "parallel needs its work under `if __name__ == '__main__':` "
                            "(the workers are spawned and import it)") from None
    finally:
        ex.shutdown(wait=True, cancel_futures=True)


def _dask_imap(fn: Callable[[T], R], items: list[T], address: str) -> Iterator[tuple[int, R]]:
    try:
        from distributed import Client
        from distributed import as_completed as dask_completed
    except ImportError:  # pragma: no cover - a dependency of the package
        raise ExecutorError("--executor dask://...: the `distributed` package is not installed "
                            "(pip install 'dask[distributed]')") from None
    try:
        client = Client(address, timeout=CONNECT_TIMEOUT_S)
    except (OSError, TimeoutError) as exc:
        raise ExecutorError(f"--executor dask://{address.removeprefix('tcp://')}: cannot reach "
                            f"a Dask scheduler at {address} ({type(exc).__name__}: {exc}); "
                            "start one with `dask scheduler` and workers with "
                            f"`dask worker {address}` (docs/performance.md)") from None
    with client:
        futures = client.map(partial(_indexed, fn), list(enumerate(items)), pure=False)
        for fut in dask_completed(futures):
            yield fut.result()


def run_in_order(results: Iterator[tuple[int, R]], n: int,
                 on_result: Callable[[int, R], Any] | None = None) -> list[R]:
    """Collect :func:`imap`'s ``(index, result)`` pairs into a list in item order.

    ``on_result(index, result)`` is called as each arrives (for progress).
    """
    out: list = [None] * n
    for i, r in results:
        out[i] = r
        if on_result is not None:
            on_result(i, r)
    return out

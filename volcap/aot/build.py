"""Compile the kernel modules ahead of time with ``numba.pycc`` (see :mod:`volcap.aot`).

Each kernel module becomes one extension module. For every signature of an entry
point in :mod:`volcap.aot.signatures` the extension exports ``<name>__<i>``: a small
function that calls the numba function, so that numba compiles the kernel itself
with its own options (``fastmath``, ``inline``) into the extension. An entry point
compiled ``parallel=True`` is compiled without it (the ahead-of-time module has no
threading layer); prange loops then run in order, with the same results.

The extension is written to a temporary file, flushed to disk and renamed to its
final name (:func:`volcap.aot.artifact_path`), so a concurrent build or a reader
never sees half of one; extensions of older builds of the module are removed.
"""

from __future__ import annotations

import importlib
import os
import shutil
import tempfile
import time
import warnings
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

from volcap.aot import KERNELS, artifact_path, current_artifact, extension_name
from volcap.aot.signatures import SIGNATURES
from volcap.jit import njit

with warnings.catch_warnings():  # pycc is pending deprecation in numba; it is what we need
    warnings.simplefilter("ignore")
    from numba.core import types
    from numba.pycc import CC

__all__ = ["BuildResult", "build", "parse_signature"]

_NAMESPACE = {k: getattr(types, k) for k in dir(types) if not k.startswith("_")}
_NAMESPACE.update(bool=types.boolean, void=types.none)


@dataclass(frozen=True)
class BuildResult:
    """What :func:`build` did for one kernel module."""

    module: str
    path: Path
    built: bool  # False: the current extension was already there
    seconds: float
    n_exports: int


def parse_signature(text: str):
    """A numba signature from ``"ret(args)"`` in :mod:`volcap.aot.signatures`'s syntax.

    Parameters
    ----------
    text : str
        E.g. ``"int64(boolean[:, :, ::1])"``.

    Returns
    -------
    numba.core.typing.Signature
    """
    sig = eval(text, {"__builtins__": {}}, _NAMESPACE)  # noqa: S307 - our own type strings
    if not hasattr(sig, "args"):
        raise ValueError(f"volcap.aot: {text!r} is not a signature (return type and arguments)")
    return sig


def _entry_function(target, n_args: int):
    """A plain Python function of ``n_args`` arguments that calls ``target``."""
    if target.targetoptions.get("parallel"):
        opts = {k: v for k, v in target.targetoptions.items()
                if k in ("fastmath", "boundscheck", "error_model")}
        target = njit(**opts)(target.py_func)
    names = ", ".join(f"a{i}" for i in range(n_args))
    scope = {"target": target}
    exec(f"def entry({names}):\n    return target({names})\n", scope)  # noqa: S102
    return scope["entry"]


def _compile(module: str, out: Path) -> int:
    mod = importlib.import_module(module)
    name = extension_name(module)
    cc = CC(name)
    cc.verbose = False
    cc.target_cpu = "host"
    n = 0
    for entry, sigs in SIGNATURES[module].items():
        target = getattr(mod, entry)
        for i, text in enumerate(sigs):
            sig = parse_signature(text)
            cc.export(f"{entry}__{i}", sig)(_entry_function(target, len(sig.args)))
            n += 1
    with tempfile.TemporaryDirectory(prefix=f".{name}-", dir=out.parent) as tmp:
        cc.output_dir = tmp
        cc.output_file = out.name
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            cc.compile()
        built = Path(tmp) / out.name
        with open(built, "rb+") as fh:
            os.fsync(fh.fileno())
        part = out.with_name(f".{out.name}.{os.getpid()}.part")
        shutil.move(str(built), part)
        os.replace(part, out)
    return n


def _remove_stale(module: str, keep: Path) -> None:
    for old in keep.parent.glob(f"{extension_name(module)}.*"):
        if old != keep and old.is_file():
            try:
                old.unlink()
            except OSError:
                pass  # in use or not ours to remove: harmless, never loaded (wrong key)


def build(modules: Iterable[str] | None = None, *, force: bool = False,
          progress: Callable[[BuildResult], None] | None = None) -> list[BuildResult]:
    """Compile the kernel modules that have no current extension.

    Parameters
    ----------
    modules : iterable of str, optional
        Kernel modules (keys of :data:`volcap.aot.KERNELS`); default all.
    force : bool
        Compile even when the current extension exists.
    progress : callable, optional
        Called with each module's :class:`BuildResult` when it is done.

    Returns
    -------
    list of BuildResult
        One per module, in order.
    """
    results = []
    for module in (KERNELS if modules is None else modules):
        if module not in KERNELS:
            raise KeyError(f"volcap.aot: {module} is not a kernel module")
        path = artifact_path(module)
        t0 = time.perf_counter()
        if force or current_artifact(module) is None:
            path.parent.mkdir(parents=True, exist_ok=True)
            n = _compile(module, path)
            built = True
        else:
            n, built = sum(len(s) for s in SIGNATURES[module].values()), False
        _remove_stale(module, path)
        result = BuildResult(module, path, built, time.perf_counter() - t0, n)
        if progress is not None:
            progress(result)
        results.append(result)
    return results

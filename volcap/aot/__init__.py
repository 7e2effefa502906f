"""The compiled kernels, ahead of time: numba's machine code without numba at run time.

Every ``_*_kernel`` module of volcap is numba code (``@njit(cache=True)``). Even with
numba's cache warm, the first kernel a process calls costs about a second before any
work: importing numba (0.45 s), loading its CPU target (0.5 s) and relinking each
cached function (10-30 ms apiece), which is most of a one-frame ``volcap estimate``.
``volcap kernels --build`` (run by ``scripts/setup.sh``) compiles the same Python
source once per installation with ``numba.pycc`` into one extension module per
kernel module; :func:`kernels` loads that extension when it is current, so a command
imports no numba at all, and falls back to the numba module otherwise.

* **Current** means built from these exact sources for this Python ABI and this CPU:
  the extension's file name carries :func:`build_key`, a SHA-256 of the kernel
  module's source, of the sources it compiles in (its ``deps`` in :data:`KERNELS`
  and :mod:`volcap.jit`), of its signatures (:mod:`volcap.aot.signatures`) and of the
  CPU's feature flags (the code is compiled for the host CPU, as numba's JIT does). A
  kernel edited after the build is therefore never run from a stale extension.
* **Same results**: the extension is compiled from the same functions with the same
  options (each entry point calls the numba function, so its ``fastmath`` and
  ``inline`` settings apply); ``tests/test_aot.py`` compares the pipeline's output
  both ways. Entry points compiled ``parallel=True`` run on one thread ahead of time.
* **Any argument types**: only the signatures the pipeline uses are compiled ahead of
  time; a call with other types (a test, a user's own arrays, a strided view) goes to
  the numba function, compiled on first use as before. The check is ours
  (:mod:`volcap.aot.argtypes`): the extension would read a strided array as if it
  were contiguous.
* ``VOLCAP_AOT=off`` in the environment always uses numba (for work on a kernel).

The builder (numba's side) is :mod:`volcap.aot.build`; this module imports no numba.
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.machinery
import importlib.util
import logging
import os
import platform
import sys
from functools import cache
from pathlib import Path

from volcap.aot.argtypes import matcher
from volcap.aot.signatures import SIGNATURES

__all__ = ["KERNELS", "AOT_ENV", "kernels", "build_key", "artifact_path", "current_artifact",
           "enabled", "extension_name"]

#: Kernel module -> the other kernel modules it compiles in (their source is part of
#: its build key).
KERNELS: dict[str, tuple[str, ...]] = {
    "volcap.hull._carving_kernel": (),
    "volcap.hull._hitmask_kernel": ("volcap.hull._carving_kernel",),
    "volcap.io._png_kernel": (),
    "volcap.skeleton._distance_kernel": (),
    "volcap.skeleton._thinning_kernel": (),
    "volcap.skeleton._label_kernel": (),
    "volcap.skeleton._morphology_kernel": ("volcap.skeleton._label_kernel",),
    "volcap.skeleton._trace_kernel": (),
    "volcap.skeleton._skeleton_kernel": ("volcap.skeleton._trace_kernel",),
    "volcap.matching._ged_kernel": (),
    "volcap.matching._scan_kernel": ("volcap.matching._ged_kernel",),
    "volcap.joints._polyline_kernel": (),
    "volcap.body._pose_kernel": (),
    "volcap.body._fit_kernel": ("volcap.body._pose_kernel",),
}

#: Environment variable: ``off`` (or ``0``) always runs the numba modules.
AOT_ENV = "VOLCAP_AOT"
#: Bump when the layout of the built extensions changes (entry names, wrappers).
_FORMAT = b"volcap-aot 1\n"
_EXT_SUFFIX = importlib.machinery.EXTENSION_SUFFIXES[0]

_log = logging.getLogger(__name__)


def enabled() -> bool:
    """False when ``$VOLCAP_AOT`` is ``off``/``0``/``no``: then :func:`kernels` is numba."""
    return os.environ.get(AOT_ENV, "").strip().lower() not in ("off", "0", "no", "false")


@cache
def _source(module: str) -> Path:
    spec = importlib.util.find_spec(module)
    if spec is None or not spec.origin:
        raise ImportError(f"volcap.aot: no source for kernel module {module}")
    return Path(spec.origin)


@cache
def _cpu_flags() -> bytes:
    """The host CPU's feature flags (the extensions are compiled for this CPU)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith(("flags", "Features")):
                return " ".join(sorted(line.split(":", 1)[1].split())).encode()
    except OSError:
        pass
    return f"{platform.machine()} {platform.processor()}".encode()


@cache
def build_key(module: str) -> str:
    """SHA-256 (hex, first 16 digits) naming the extension built for ``module``.

    Parameters
    ----------
    module : str
        A key of :data:`KERNELS`.

    Returns
    -------
    str
        Changes with the sources compiled in, the signatures, the Python ABI and the
        host CPU's features.
    """
    h = hashlib.sha256(_FORMAT)
    h.update(_EXT_SUFFIX.encode())
    h.update(_cpu_flags())
    for mod in (module, *KERNELS[module], "volcap.jit"):
        h.update(mod.encode())
        h.update(_source(mod).read_bytes())
    h.update(repr(sorted(SIGNATURES[module].items())).encode())
    return h.hexdigest()[:16]


def extension_name(module: str) -> str:
    """The extension module's own name (``_carving_kernel_aot`` for ``..._carving_kernel``)."""
    return module.rpartition(".")[2] + "_aot"


def artifact_path(module: str) -> Path:
    """Where the current extension of ``module`` lives (beside numba's own cache)."""
    src = _source(module)
    return src.parent / "__pycache__" / f"{extension_name(module)}.{build_key(module)}{_EXT_SUFFIX}"


def current_artifact(module: str) -> Path | None:
    """The current extension of ``module`` if it has been built, else None."""
    path = artifact_path(module)
    return path if path.is_file() else None


class _Entry:
    """One entry point: its compiled-ahead overloads, numba for other argument types."""

    __slots__ = ("_aot", "_owner", "_name")

    def __init__(self, aot: tuple, owner: "_Kernels", name: str):
        self._aot, self._owner, self._name = aot, owner, name

    def __call__(self, *args):
        # The extension does not check array layouts itself (volcap.aot.argtypes).
        for accepts, fn in self._aot:
            if accepts(args):
                return fn(*args)
        _log.debug("%s.%s: argument types not compiled ahead of time; using numba",
                   self._owner.__name__, self._name)
        return getattr(self._owner.jit_module(), self._name)(*args)

    def __repr__(self) -> str:
        return f"<ahead-of-time kernel {self._owner.__name__}.{self._name}>"


class _Kernels:
    """The entry points of one kernel module, from its extension (see :func:`kernels`)."""

    def __init__(self, module: str, ext):
        self.__name__ = module
        self.__file__ = str(_source(module))
        self._ext = ext

    def jit_module(self):
        """The numba module itself (imported, with numba, on first use)."""
        return importlib.import_module(self.__name__)

    def __getattr__(self, name: str):
        if name.startswith("__"):
            raise AttributeError(name)
        sigs = SIGNATURES[self.__name__].get(name, ())
        aot = tuple((matcher(text), getattr(self._ext, f"{name}__{i}"))
                    for i, text in enumerate(sigs))
        value = _Entry(aot, self, name) if aot else getattr(self.jit_module(), name)
        setattr(self, name, value)
        return value


def _load_extension(module: str, path: Path):
    name = module.rpartition(".")[0] + "." + extension_name(module)
    if name in sys.modules:
        return sys.modules[name]
    loader = importlib.machinery.ExtensionFileLoader(name, str(path))
    spec = importlib.util.spec_from_file_location(name, str(path), loader=loader)
    ext = importlib.util.module_from_spec(spec)
    loader.exec_module(ext)
    sys.modules[name] = ext
    return ext


def kernels(module: str):
    """The compiled kernels of ``module``: ahead of time if built and current, else numba.

    Parameters
    ----------
    module : str
        A kernel module (a key of :data:`KERNELS`), e.g. ``"volcap.hull._carving_kernel"``.

    Returns
    -------
    object
        Its functions as attributes (and ``__file__``, the kernel's source). Without a
        current extension, or with ``$VOLCAP_AOT`` off, the numba module itself.

    Examples
    --------
    >>> k = kernels("volcap.skeleton._label_kernel")
    >>> import numpy as np
    >>> int(k.count6(np.ones((2, 2, 2), bool)))
    1
    """
    if module not in KERNELS:
        raise KeyError(f"volcap.aot: {module} is not a kernel module ({', '.join(KERNELS)})")
    path = current_artifact(module) if enabled() else None
    if path is not None:
        try:
            return _Kernels(module, _load_extension(module, path))
        except ImportError as exc:  # damaged or built for another platform: numba instead
            _log.warning("volcap.aot: cannot load %s (%s); using numba", path, exc)
    return importlib.import_module(module)

"""Public names of a package, imported from their modules on first use.

The package ``__init__`` files of volcap name their public API the way
scikit-image does (scientific-python SPEC 1, lazy loading): ``volcap.thin`` or
``volcap.hull.carve`` works, but the defining module is imported only when the
name is first read. This keeps two properties of the layout:

* ``import volcap`` and ``volcap --help`` stay light (the numba kernels, networkx
  and scipy are paid for by the stage that needs them, not by every command);
* the subpackages depend on each other only module to module (``volcap.io.capture``
  needs ``volcap.hull.cameras``, which needs ``volcap.io.atomic``), so an eager
  ``__init__`` that imported all of its modules would close an import cycle.

Code inside volcap never reads these names: it imports from the defining module.

:func:`module` is the same idea for a third-party module that only a rarely
taken branch needs (``scipy.ndimage`` for 6- or 18-connected morphology and
background subtraction from colour images): the name is bound at the top of
the importing module, and the import happens when an attribute is first read,
so a command that never takes the branch does not pay for it.

:func:`preload_extension` loads one compiled submodule without its package's
``__init__``: numba checks for BLAS by importing ``scipy.linalg.cython_blas``
the first time any kernel runs, which would otherwise import all of
``scipy.linalg`` (0.3-0.5 s) for two tables of function pointers.
"""

from __future__ import annotations

import importlib
import importlib.machinery
import importlib.util
import sys
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

__all__ = ["attach", "module", "preload_extension"]


def attach(package: str, exports: Mapping[str, Sequence[str]]
           ) -> tuple[Callable[[str], object], Callable[[], list[str]], list[str]]:
    """Module-level ``__getattr__``, ``__dir__`` and ``__all__`` for a package.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    exports : mapping of str to sequence of str
        Module (relative to ``package``) -> the public names it defines.

    Returns
    -------
    getattr_, dir_, all_
        To assign to the package's ``__getattr__``, ``__dir__`` and ``__all__``
        (PEP 562). A name is imported from its module when first read and then
        cached on the package.

    Examples
    --------
    >>> getattr_, dir_, all_ = attach("volcap.io", {"atomic": ["atomic_write_text"]})
    >>> all_
    ['atomic_write_text']
    >>> getattr_("atomic_write_text").__module__
    'volcap.io.atomic'
    """
    where = {name: f"{package}.{module}" for module, names in exports.items() for name in names}

    def getattr_(name: str):
        try:
            module = where[name]
        except KeyError:
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        value = getattr(importlib.import_module(module), name)
        setattr(sys.modules[package], name, value)
        return value

    def dir_() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(where))

    return getattr_, dir_, sorted(where)


class _LazyModule:
    """Stand-in for a module, imported when an attribute is first read."""

    def __init__(self, name: str):
        self._name = name

    def __getattr__(self, attr: str):
        return getattr(importlib.import_module(self._name), attr)

    def __repr__(self) -> str:
        return f"<lazy module {self._name!r}>"


def module(name: str) -> object:
    """A stand-in for module ``name`` that imports it on first attribute access.

    Parameters
    ----------
    name : str
        Absolute module name, e.g. ``"scipy.ndimage"``.

    Returns
    -------
    object
        ``module(name).attr`` is ``importlib.import_module(name).attr``.

    Examples
    --------
    >>> json = module("json")
    >>> json.dumps([1])
    '[1]'
    """
    return _LazyModule(name)


def preload_extension(name: str) -> bool:
    """Import the compiled module ``name`` without running its package's ``__init__``.

    ``import a.b.c`` runs ``a/b/__init__.py`` first. For a compiled (C, Cython)
    module that needs nothing from its package, such as ``scipy.linalg.cython_blas``
    (a table of BLAS function pointers), this loads the module file directly and
    registers it in ``sys.modules``, where a later ``import a.b.c``, ``from a.b
    import c`` or a C-level import finds it. ``a`` itself is imported (to find
    the file). If ``a.b`` is imported later, it works as usual, except that
    the attribute ``a.b.c`` is not set on it (``from a.b import c`` and
    ``import a.b.c as c`` still find the module).

    Parameters
    ----------
    name : str
        Absolute name of an extension module, at least two levels deep.

    Returns
    -------
    bool
        True if the module is now in ``sys.modules`` (loaded here or before);
        False if it was not found or failed to load (nothing is changed, and a
        normal import will then do what it always does).

    Examples
    --------
    >>> preload_extension("_json_not_a_package")
    False
    >>> preload_extension("json.no_such_module")
    False
    """
    if name in sys.modules:
        return True
    package, _, leaf = name.rpartition(".")
    if not package:
        return False
    if package in sys.modules:
        where = getattr(sys.modules[package], "__path__", None)
    else:
        try:
            spec = importlib.util.find_spec(package)  # imports package's parents only
        except (ImportError, ValueError):
            return False
        where = spec.submodule_search_locations if spec is not None else None
    for folder in where or ():
        for suffix in importlib.machinery.EXTENSION_SUFFIXES:
            path = Path(folder) / (leaf + suffix)
            if path.is_file():
                return _load_extension(name, path)
    return False


def _load_extension(name: str, path: Path) -> bool:
    loader = importlib.machinery.ExtensionFileLoader(name, str(path))
    spec = importlib.util.spec_from_file_location(name, path, loader=loader)
    try:
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        loader.exec_module(mod)
    except Exception:  # noqa: BLE001 - any failure leaves the normal import to try
        sys.modules.pop(name, None)
        return False
    return True

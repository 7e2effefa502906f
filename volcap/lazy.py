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
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping, Sequence

__all__ = ["attach", "module"]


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

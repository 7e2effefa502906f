"""Which Python arguments a compiled-ahead signature accepts, decided without numba.

An extension built by ``numba.pycc`` converts its arguments without checking an
array's memory layout: a Fortran-ordered or strided array passed to a ``[:, ::1]``
argument is read as if it were C-contiguous, and the kernel silently computes on
the wrong voxels. numba's own dispatcher would have compiled another overload.
:func:`matcher` therefore reads a signature of :mod:`volcap.aot.signatures` and
returns a test that accepts exactly the arguments numba would give that signature
(same dtype, dimensions, contiguity, writability; same scalar kinds); the others
go to the numba function.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["matcher"]


@dataclass(frozen=True)
class _Scalar:
    name: str

    def __getitem__(self, dims) -> "_Array":
        dims = dims if isinstance(dims, tuple) else (dims,)
        contiguous = isinstance(dims[-1], slice) and dims[-1].step == 1
        return _Array(self.name, len(dims), "C" if contiguous else "A", False)

    def __call__(self, *args) -> "_Signature":
        return _Signature(self, args)

    def accepts(self, x) -> bool:
        if self.name == "boolean":
            return isinstance(x, (bool, np.bool_))
        if isinstance(x, (bool, np.bool_)):
            return False
        if self.name == "int64":
            return isinstance(x, (int, np.int64))
        if self.name == "float64":
            return isinstance(x, (float, np.float64))
        return False  # a scalar type the pipeline does not pass: numba decides


@dataclass(frozen=True)
class _Array:
    dtype: str
    ndim: int
    layout: str
    readonly: bool

    def __call__(self, *args) -> "_Signature":
        return _Signature(self, args)

    def accepts(self, x) -> bool:
        if not isinstance(x, np.ndarray) or x.ndim != self.ndim:
            return False
        dtype = np.dtype(bool) if self.dtype == "boolean" else np.dtype(self.dtype)
        flags = x.flags
        return (x.dtype == dtype and flags.aligned
                and (self.layout != "C" or flags.c_contiguous)
                and (self.readonly or flags.writeable))


@dataclass(frozen=True)
class _Tuple:
    items: tuple

    def __call__(self, *args) -> "_Signature":
        return _Signature(self, args)

    def accepts(self, x) -> bool:
        return (isinstance(x, tuple) and len(x) == len(self.items)
                and all(t.accepts(v) for t, v in zip(self.items, x)))


@dataclass(frozen=True)
class _Signature:
    ret: object
    args: tuple


def _array(dtype: _Scalar, ndim: int, layout: str, readonly: bool = False) -> _Array:
    return _Array(dtype.name, ndim, layout, readonly)


_NAMES = {n: _Scalar(n) for n in ("float64", "float32", "int64", "int32", "int16", "int8",
                                  "uint64", "uint32", "uint16", "uint8", "boolean")}
_NAMES.update(void=_Scalar("void"), Array=_array,
              UniTuple=lambda t, n: _Tuple((t,) * n), Tuple=lambda ts: _Tuple(tuple(ts)))


def matcher(signature: str) -> Callable[[Sequence], bool]:
    """A test of whether a call's arguments have the types of ``signature``.

    Parameters
    ----------
    signature : str
        ``"ret(args)"`` in the syntax of :mod:`volcap.aot.signatures`.

    Returns
    -------
    callable
        ``accepts(args) -> bool`` for the tuple of positional arguments.

    Examples
    --------
    >>> import numpy as np
    >>> ok = matcher("int64(boolean[:, :, ::1], float64)")
    >>> a = np.zeros((2, 3, 4), bool)
    >>> ok((a, 1.0)), ok((np.asfortranarray(a), 1.0)), ok((a, 1)), ok((a,))
    (True, False, False, False)
    """
    sig = eval(signature, {"__builtins__": {}}, _NAMES)  # noqa: S307 - our own type strings
    if not isinstance(sig, _Signature):
        raise ValueError(f"volcap.aot: {signature!r} is not a signature")
    specs = sig.args

    def accepts(args: Sequence) -> bool:
        return len(args) == len(specs) and all(t.accepts(a) for t, a in zip(specs, args))

    return accepts

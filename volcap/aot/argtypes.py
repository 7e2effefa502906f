"""Which Python arguments a compiled-ahead signature accepts, decided without numba.

An extension built by ``numba.pycc`` converts its arguments without checking them: a
float64 array passed for a bool one crashes the process, and a Fortran-ordered or
strided array passed to a ``[:, ::1]`` argument is read as if it were C-contiguous,
so the kernel silently computes on the wrong voxels. numba's own dispatcher would
have compiled another overload. :func:`matcher` therefore reads a signature of
:mod:`volcap.aot.signatures` and returns a test that accepts exactly the arguments
numba would give that signature (same dtype, dimensions, contiguity, writability;
same scalar kinds); the others go to the numba function.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["matcher"]


_SCALAR_TYPES = {"boolean": (bool, np.bool_), "int64": (int, np.int64),
                 "float64": (float, np.float64)}


@dataclass(frozen=True)
class _Scalar:
    name: str

    def __getitem__(self, dims) -> "_Array":
        dims = dims if isinstance(dims, tuple) else (dims,)
        contiguous = isinstance(dims[-1], slice) and dims[-1].step == 1
        return _Array(self.name, len(dims), "C" if contiguous else "A", False)

    def __call__(self, *args) -> "_Signature":
        return _Signature(self, args)

    def test(self, x: str, env: dict) -> str:
        # exact types, as numba's typeof sees them (a bool is not an int64 here)
        if self.name not in _SCALAR_TYPES:
            return "False"  # a scalar type the pipeline does not pass: numba decides
        key = f"_T{len(env)}"
        env[key] = _SCALAR_TYPES[self.name]
        return f"type({x}) in {key}"


@dataclass(frozen=True)
class _Array:
    dtype: str
    ndim: int
    layout: str
    readonly: bool

    def __call__(self, *args) -> "_Signature":
        return _Signature(self, args)

    def test(self, x: str, env: dict) -> str:
        key = f"_D{len(env)}"
        env[key] = np.dtype(bool) if self.dtype == "boolean" else np.dtype(self.dtype)
        flags = f"_f{len(env)}"
        env[flags] = None  # reserves the name
        parts = [f"type({x}) is _ndarray", f"{x}.ndim == {self.ndim}", f"{x}.dtype == {key}",
                 f"({flags} := {x}.flags).aligned"]
        if self.layout == "C":
            parts.append(f"{flags}.c_contiguous")
        if not self.readonly:
            parts.append(f"{flags}.writeable")
        return "(" + " and ".join(parts) + ")"


@dataclass(frozen=True)
class _Tuple:
    items: tuple

    def __call__(self, *args) -> "_Signature":
        return _Signature(self, args)

    def test(self, x: str, env: dict) -> str:
        parts = [f"type({x}) is tuple", f"len({x}) == {len(self.items)}"]
        parts += [t.test(f"{x}[{j}]", env) for j, t in enumerate(self.items)]
        return "(" + " and ".join(parts) + ")"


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
    # One generated expression per signature: a call's check costs about a microsecond
    # (the kernels are called a few hundred times per frame).
    env: dict = {"_ndarray": np.ndarray}
    n = len(sig.args)
    names = [f"a{i}" for i in range(n)]
    tests = [t.test(x, env) for t, x in zip(sig.args, names)] or ["True"]
    unpack = f"    {', '.join(names)}, = args\n" if n else ""
    src = (f"def accepts(args):\n    if len(args) != {n}:\n        return False\n{unpack}"
           f"    return {' and '.join(tests)}\n")
    scope = {k: v for k, v in env.items() if v is not None}
    exec(src, scope)  # noqa: S102 - generated from our own type strings
    return scope["accepts"]

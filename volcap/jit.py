"""numba's ``njit`` and ``prange`` for the compiled kernels (the ``_*_kernel`` modules), and a
cache ``prefetch`` for them.

The kernels import numba from here rather than directly so that one thing is done
before any of them runs: the first compiled function a process calls makes numba
load its whole CPU target, and on the way ``numba.np.arraymath`` checks for BLAS by
importing ``scipy.linalg.cython_blas``, which runs all of ``scipy/linalg/__init__.py``
(0.3-0.5 s of a one-frame ``volcap estimate``; the pipeline itself uses no
``scipy.linalg``). :func:`volcap.lazy.preload_extension` loads that module and
``scipy.linalg.cython_lapack`` (what a kernel calling ``np.linalg`` binds to at
run time) on their own. Results do not change: the kernels call the same
scipy BLAS/LAPACK functions; only ``scipy/linalg/__init__.py`` is not run.
If the preload fails (another scipy layout), numba imports scipy.linalg as before.
"""

from __future__ import annotations

import llvmlite.ir as ir
from numba import njit, prange
from numba.core import cgutils, types
from numba.extending import intrinsic

from volcap.lazy import preload_extension

__all__ = ["njit", "prange", "prefetch", "BLAS_PRELOADED"]

#: True when scipy's BLAS and LAPACK tables were loaded without ``scipy.linalg``.
BLAS_PRELOADED = all([preload_extension("scipy.linalg.cython_blas"),
                      preload_extension("scipy.linalg.cython_lapack")])


@intrinsic
def prefetch(typingctx, arr, idx):
    """In a kernel, ``prefetch(arr, i)`` asks the CPU to fetch ``arr[i]`` into the cache
    (LLVM's ``llvm.prefetch``: a read, kept in every cache level); it changes no result,
    and an index past the array does not fault."""
    def codegen(context, builder, signature, args):
        ary = context.make_array(signature.args[0])(context, builder, args[0])
        i8p = ir.IntType(8).as_pointer()
        i32 = ir.IntType(32)
        fn = cgutils.get_or_insert_function(
            builder.module, ir.FunctionType(ir.VoidType(), [i8p, i32, i32, i32]),
            "llvm.prefetch.p0i8")
        ptr = builder.bitcast(builder.gep(ary.data, [args[1]]), i8p)
        builder.call(fn, [ptr, ir.Constant(i32, 0), ir.Constant(i32, 3), ir.Constant(i32, 1)])
        return context.get_dummy_value()
    return types.void(arr, idx), codegen

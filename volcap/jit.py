"""numba's ``njit`` and ``prange`` for the compiled kernels (the ``_*_kernel`` modules).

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

from numba import njit, prange

from volcap.lazy import preload_extension

__all__ = ["njit", "prange", "BLAS_PRELOADED"]

#: True when scipy's BLAS and LAPACK tables were loaded without ``scipy.linalg``.
BLAS_PRELOADED = all([preload_extension("scipy.linalg.cython_blas"),
                      preload_extension("scipy.linalg.cython_lapack")])

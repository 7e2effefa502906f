"""volcap.jit: the kernels' numba, without scipy.linalg on the way."""

from __future__ import annotations

import numpy as np
import pytest

from tests.fixtures.subprocess_json import run_json
from volcap.jit import njit, prefetch


def test_running_a_kernel_does_not_import_scipy_linalg():
    # the squared EDT of a 3x3x3 block: centre voxel 2 away from the outside (4 squared)
    got = run_json("import json, sys\n"
                   "import numpy as np\n"
                   "from volcap.skeleton.distance import squared_edt\n"
                   "occ = np.zeros((5, 5, 5), bool); occ[1:4, 1:4, 1:4] = True\n"
                   "d = squared_edt(occ, method='window')\n"
                   "print(json.dumps([int(d[2, 2, 2]), int(d[1, 1, 1]),\n"
                   "                  'numba.np.arraymath' in sys.modules,\n"
                   "                  'scipy.linalg' in sys.modules,\n"
                   "                  'scipy.linalg.cython_blas' in sys.modules]))",
                   env={"VOLCAP_AOT": "off"})  # the numba kernel, not its compiled-ahead copy
    assert got == [4, 1, True, False, True]


@pytest.mark.slow  # compiling np.linalg in numba: 15-40 s on 2 shared cores
def test_linear_algebra_in_a_kernel_still_binds_scipy_lapack():
    # A kernel compiled after the preload calls LAPACK (solve, eigh) and BLAS (@)
    # through the preloaded tables; numpy gives the reference.
    got = run_json("import json\n"
                   "import numpy as np\n"
                   "from volcap.jit import BLAS_PRELOADED, njit\n"
                   "@njit\n"
                   "def f(a, b):\n"
                   "    w, v = np.linalg.eigh(a @ a.T)\n"
                   "    return np.linalg.solve(a, b), w\n"
                   "a = np.array([[4.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 2.0]])\n"
                   "b = np.array([1.0, 2.0, 3.0])\n"
                   "x, w = f(a, b)\n"
                   "ok = np.allclose(x, np.linalg.solve(a, b)) and "
                   "np.allclose(w, np.linalg.eigvalsh(a @ a.T))\n"
                   "print(json.dumps([BLAS_PRELOADED, bool(ok)]))")
    assert got == [True, True]


def test_prefetch_compiles_and_changes_nothing():
    @njit
    def total(a, ahead):
        s = 0
        for i in range(len(a)):
            prefetch(a, i + ahead)  # also past the end: a hint, never a load
            s += a[i]
        return s

    a = np.arange(1000, dtype=np.int64)
    assert total(a, 0) == total(a, 64) == total(a, 10 ** 6) == int(a.sum())

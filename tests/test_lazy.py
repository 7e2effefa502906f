"""volcap.lazy: names imported on first use, and a compiled submodule loaded on its own."""

from __future__ import annotations

import sys

from tests.fixtures.subprocess_json import run_json
from volcap.lazy import module, preload_extension


def test_lazy_module_imports_on_first_attribute():
    got = run_json("import json as j, sys\n"
                   "from volcap.lazy import module\n"
                   "m = module('colorsys')\n"
                   "before = 'colorsys' in sys.modules\n"
                   "v = m.rgb_to_hsv(1.0, 0.0, 0.0)\n"
                   "print(j.dumps([before, 'colorsys' in sys.modules, list(v)]))")
    assert got == [False, True, [0.0, 1.0, 1.0]]
    assert "colorsys" in repr(module("colorsys"))


def test_preload_extension_loads_the_module_without_its_package():
    got = run_json("import json, sys\n"
                   "from volcap.lazy import preload_extension\n"
                   "ok = preload_extension('scipy.linalg.cython_blas')\n"
                   "pkg_after_preload = 'scipy.linalg' in sys.modules\n"
                   "import scipy.linalg.cython_blas as b\n"
                   "capi = sorted(b.__pyx_capi__)[:1]\n"
                   "again = preload_extension('scipy.linalg.cython_blas')\n"
                   "import scipy.linalg\n"
                   "from scipy.linalg import cython_blas\n"
                   "print(json.dumps([ok, pkg_after_preload, capi != [], again,\n"
                   "                  cython_blas is b, scipy.linalg.norm([3.0, 4.0])]))")
    assert got == [True, False, True, True, True, 5.0]


def test_preload_extension_refuses_what_it_cannot_find():
    assert preload_extension("no_such_package_xyz.mod") is False
    assert preload_extension("json.no_such_module") is False
    assert preload_extension("no_dots") is False
    assert "json.no_such_module" not in sys.modules
    # a pure-Python module is not an extension: the normal import is left to do it
    assert preload_extension("email.no_such_extension") is False

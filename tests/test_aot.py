"""volcap.aot: the kernels compiled ahead of time give numba's results without numba.

Ground truth is the numba module itself (``VOLCAP_AOT=off``): the same RESULT.json
from a rendered capture, in both joint modes, and the same values from an entry
point called with argument types that were not compiled ahead of time.
"""

from __future__ import annotations

import ast
import importlib
import json
import logging
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from volcap import aot
from volcap.aot import KERNELS, build_key, current_artifact, kernels
from volcap.aot.argtypes import matcher
from volcap.aot.signatures import SIGNATURES
from volcap.cli import main as volcap
from volcap.hull.cameras import studio8

REPO = Path(aot.__file__).resolve().parent.parent.parent
ALL_BUILT = all(current_artifact(m) is not None for m in KERNELS)
NOT_BUILT = "the kernels are not built ahead of time: run `volcap kernels --build`"


def _kernel_files() -> set[str]:
    return {".".join(p.relative_to(REPO).with_suffix("").parts)
            for p in (REPO / "volcap").rglob("_*_kernel.py")}


def test_every_kernel_module_is_listed_with_the_kernels_it_compiles_in():
    assert set(KERNELS) == _kernel_files() == set(SIGNATURES)
    for module, deps in KERNELS.items():
        tree = ast.parse((REPO / (module.replace(".", "/") + ".py")).read_text())
        imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
        assert imported & set(KERNELS) == set(deps), module


def test_no_module_imports_a_kernel_module_except_through_kernels():
    # A direct import would load numba (the kernels' own module) at start-up.
    bad = []
    for path in (REPO / "volcap").rglob("*.py"):
        if path.name.endswith("_kernel.py") or "aot" in path.parts:
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            names = []
            if isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            bad += [f"{path.relative_to(REPO)}:{node.lineno}" for n in names if n in KERNELS]
    assert not bad, "import kernel modules through volcap.aot.kernels:\n" + "\n".join(bad)


def test_every_signature_parses_and_names_a_compiled_function():
    from volcap.aot.build import parse_signature  # imports numba

    for module, entries in SIGNATURES.items():
        mod = importlib.import_module(module)
        for name, sigs in entries.items():
            assert hasattr(getattr(mod, name), "py_func"), f"{module}.{name} is not compiled"
            for text in sigs:
                sig = parse_signature(text)
                assert sig.return_type is not None and len(sig.args) == \
                    getattr(mod, name).py_func.__code__.co_argcount, (module, name)
    with pytest.raises(ValueError, match="not a signature"):
        parse_signature("int64")


def test_the_build_key_follows_the_source(tmp_path, monkeypatch):
    module = "volcap.skeleton._label_kernel"
    copy = tmp_path / "_label_kernel.py"
    copy.write_text((REPO / "volcap/skeleton/_label_kernel.py").read_text())
    real = aot._source
    monkeypatch.setattr(aot, "_source", lambda m: copy if m == module else real(m))
    key = build_key.__wrapped__(module)
    assert key == build_key(module)  # same bytes, same key
    copy.write_text(copy.read_text() + "\n# edited\n")
    assert build_key.__wrapped__(module) != key
    # a signature is part of the key too
    monkeypatch.setitem(SIGNATURES, module, {**SIGNATURES[module], "count6": ("int64(boolean[:, :, :])",)})
    assert build_key.__wrapped__(module) not in (key, build_key(module))


def test_off_in_the_environment_gives_the_numba_module(monkeypatch):
    monkeypatch.setenv("VOLCAP_AOT", "off")
    assert kernels("volcap.skeleton._label_kernel") is \
        importlib.import_module("volcap.skeleton._label_kernel")
    with pytest.raises(KeyError, match="not a kernel module"):
        kernels("volcap.skeleton.distance")


def test_a_damaged_extension_falls_back_to_numba(tmp_path, monkeypatch, caplog):
    module = "volcap.skeleton._label_kernel"
    bad = tmp_path / "_label_kernel_aot.so"
    bad.write_bytes(b"not an ELF file")
    monkeypatch.setattr(aot, "current_artifact", lambda m: bad)
    monkeypatch.delitem(sys.modules, "volcap.skeleton._label_kernel_aot", raising=False)
    monkeypatch.delenv("VOLCAP_AOT", raising=False)
    with caplog.at_level(logging.WARNING, logger="volcap.aot"):
        got = kernels(module)
    assert got is importlib.import_module(module)
    assert "cannot load" in caplog.text and str(bad) in caplog.text


def test_other_argument_types_run_numba_with_the_same_result():
    assert ALL_BUILT, NOT_BUILT
    k = kernels("volcap.skeleton._label_kernel")
    jit = importlib.import_module("volcap.skeleton._label_kernel")
    assert k is not jit  # the extension is loaded
    occ = np.zeros((6, 7, 8), bool)
    occ[1:3, 1:5, 1:7] = True
    occ[4, 5, 6] = True
    # C-contiguous bool (compiled ahead), then Fortran order, a strided view and uint8,
    # which the extension would misread or crash on: they must reach numba
    for arr in (occ, np.asfortranarray(occ), occ[:, :, ::-1], occ.view(np.uint8)):
        assert int(k.count6(arr)) == int(jit.count6(arr)) == 2
    labels, n = k.label26(occ)
    ref, n_ref = jit.label26(occ)
    assert n == n_ref == 2 and np.array_equal(labels, ref)


def test_argument_checks_follow_numba_types():
    ok = matcher("Tuple((int32[::1], int64))(Tuple((float64[:, ::1], int64[::1])), "
                 "Array(boolean, 2, 'C', readonly=True), boolean, int64, float64)")
    ro = np.zeros((2, 2), bool)
    ro.flags.writeable = False
    pair = (np.zeros((3, 2)), np.zeros(3, np.int64))
    assert ok((pair, ro, True, 1, 1.0))
    assert ok((pair, np.zeros((2, 2), bool), np.bool_(False), np.int64(1), np.float64(1)))
    bad = [((pair[0].T, pair[1]), ro, True, 1, 1.0),         # not C-contiguous
           ((pair[0], pair[1].astype(np.int32)), ro, True, 1, 1.0),  # dtype
           (pair, ro[0], True, 1, 1.0),                       # dimensions
           (pair, ro, 1, 1, 1.0), (pair, ro, True, True, 1.0),  # a bool is not an int
           (pair, ro, True, 1, 1), (pair, ro, True, 1.0, 1.0),  # nor an int a float
           (list(pair), ro, True, 1, 1.0), (pair, ro, True, 1)]  # a list; too few
    assert not any(ok(args) for args in bad)
    read_only = np.zeros((3, 2))
    read_only.flags.writeable = False
    assert not matcher("int64(float64[:, ::1])")((read_only,))  # it may write


def test_the_listing_says_which_modules_are_built(capsys):
    rc = volcap(["kernels"])
    out = capsys.readouterr().out
    assert rc == (0 if ALL_BUILT else 1)
    assert len(out.splitlines()) == len(KERNELS)
    assert all(m in out for m in KERNELS)


# ----------------------------------------------------------------- end to end
@pytest.fixture(scope="module")
def capture(tmp_path_factory):
    from mgdb_tools.cli import main as mgdb
    from synth.frames import iter_library_frames, write_capture

    root = tmp_path_factory.mktemp("aot")
    assert mgdb(["generate", str(root / "db"), "--poses", "t_pose,a_pose,rest,walk_l",
                 "--quiet"]) == 0
    write_capture(root / "cap", iter_library_frames(["walk_l", "a_pose"]), rig=studio8(),
                  progress=False)
    return root


_RUN = """
import json, sys
from volcap.cli import main
rc = main(sys.argv[1:])
print(json.dumps([rc, 'numba' in sys.modules]))
"""


def _estimate(root: Path, out: Path, mode: str, aot_on: bool, cache: Path):
    env = {**os.environ, "VOLCAP_CACHE_DIR": str(cache), "VOLCAP_AOT": "auto" if aot_on else "off",
           "PYTHONPATH": str(REPO)}
    proc = subprocess.run([sys.executable, "-c", _RUN, "estimate", str(root / "cap"),
                           "--mgdb", str(root / "db"), "--out", str(out), "--joints", mode,
                           "--quiet"], capture_output=True, text=True, cwd=REPO, env=env)
    assert proc.returncode == 0, proc.stderr
    rc, numba_loaded = json.loads(proc.stdout.strip().splitlines()[-1])
    doc = json.loads(out.read_text())
    frames = [{k: v for k, v in f.items() if k != "timings_ms"} for f in doc["frames"]]
    return rc, numba_loaded, frames


@pytest.mark.slow  # four fresh processes, each carving tables from scratch
@pytest.mark.parametrize("mode", ["polyline", "body"])
def test_estimate_without_numba_gives_the_numba_result(capture, tmp_path, mode):
    assert ALL_BUILT, NOT_BUILT
    # Separate carving caches: each run computes the rig's tables with its own kernels.
    rc_a, numba_a, aot_frames = _estimate(capture, tmp_path / "aot.json", mode, True,
                                          tmp_path / "cache-aot")
    rc_j, numba_j, jit_frames = _estimate(capture, tmp_path / "jit.json", mode, False,
                                          tmp_path / "cache-jit")
    assert (rc_a, rc_j) == (0, 0)
    assert numba_a is False and numba_j is True
    assert len(aot_frames) == 2 and all("joints" in f for f in aot_frames)
    assert aot_frames == jit_frames


@pytest.mark.slow  # two processes compile one kernel module at once: about 15 s
def test_two_builds_at_once_both_succeed_and_leave_one_loadable_extension(tmp_path):
    module = "volcap.skeleton._label_kernel"
    code = ("import sys\nfrom volcap.aot.build import build\n"
            "r, = build([sys.argv[1]], force=True)\nprint(r.path)")
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    procs = [subprocess.Popen([sys.executable, "-c", code, module], env=env, cwd=REPO,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outs = [p.communicate(timeout=600) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    paths = {o.strip().splitlines()[-1] for o, _ in outs}
    assert paths == {str(aot.artifact_path(module))}
    folder = aot.artifact_path(module).parent
    name = aot.extension_name(module)
    assert [p.name for p in folder.glob(f"{name}.*")] == [aot.artifact_path(module).name]
    assert not list(folder.glob(f".{name}*"))  # no temporary file or directory left
    # a fresh process loads what they wrote, without numba
    got = subprocess.run([sys.executable, "-c", _LOADS, module], env=env, cwd=REPO,
                         capture_output=True, text=True)
    assert got.returncode == 0, got.stderr
    assert json.loads(got.stdout.strip().splitlines()[-1]) == [2, False]


_LOADS = """
import json, sys
import numpy as np
from volcap.aot import kernels
k = kernels(sys.argv[1])
occ = np.zeros((4, 4, 4), bool); occ[0, 0, 0] = occ[3, 3, 3] = True
print(json.dumps([int(k.label26(occ)[1]), 'numba' in sys.modules]))
"""

"""What `volcap estimate` loads: the pipeline (and in body mode the body fit), nothing else.

A fresh process estimates one frame (the stick figure's exact silhouettes, a database
of 40 shipped graphs) and reports its ``sys.modules``. The body fit's scipy.spatial,
scipy.linalg (numba's BLAS check, see volcap.jit), the export package, plotting, the
review tool and the progress bar (no terminal) must not be among them, nor numba itself:
the kernels run from their ahead-of-time build (volcap.aot). Each costs 0.1-1 s of a
one-frame command's start-up (docs/performance.md, Cold start).
"""

from __future__ import annotations

import io
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.fixtures.masks import render_shape_mask
from tests.fixtures.solids import stick_figure
from volcap.cli.tools import NoBar, progress_bar
from volcap.hull.cameras import studio8
from volcap.io.capture import CaptureWriter

REPO = Path(__file__).resolve().parents[2]
#: Module prefixes a polyline estimate must not import.
NOT_LOADED = ("numba", "llvmlite", "scipy.linalg", "scipy.spatial", "scipy.ndimage", "scipy.sparse", "matplotlib",
              "tqdm", "textual", "open3d", "trimesh", "pyrender", "OpenGL", "dask",
              "volcap.body.frame", "volcap.export", "volcap.evaluation", "mgdb_tools", "synth")
#: Loaded on their own, without scipy/linalg/__init__.py, when numba runs (volcap.jit).
PRELOADED = ("scipy.linalg.cython_blas", "scipy.linalg.cython_lapack")

RUN = """
import json, sys
from volcap.cli import main
rc = main(sys.argv[1:])
print(json.dumps([rc, sorted(sys.modules)]))
"""


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    root = tmp_path_factory.mktemp("imports")
    rig = studio8(160, 120)
    fig = stick_figure()
    with CaptureWriter(root / "cap", rig) as w:
        w.write_masks(0, [render_shape_mask(c, fig) for c in rig])
    (root / "db" / "graphs").mkdir(parents=True)
    shutil.copy2(REPO / "mgdb" / "mgdb.yaml", root / "db" / "mgdb.yaml")
    for f in sorted((REPO / "mgdb" / "graphs").glob("*.yaml"))[::120][:40]:
        shutil.copy2(f, root / "db" / "graphs" / f.name)
    return root


def _estimate(root: Path, *extra: str) -> tuple[int, list[str]]:
    out = subprocess.run(
        [sys.executable, "-c", RUN, "estimate", str(root / "cap"), "--mgdb", str(root / "db"),
         "--out", str(root / "r.json"), "--pitch", "0.04", *extra],
        capture_output=True, text=True, cwd=REPO, stdin=subprocess.DEVNULL,
        env={**os.environ, "PYTHONPATH": str(REPO)})
    assert out.returncode == 0, out.stderr
    rc, modules = json.loads(out.stdout.strip().splitlines()[-1])
    return rc, modules


def _unwanted(modules, allowed=()) -> list[str]:
    return [m for m in modules if m not in PRELOADED and not m.startswith(allowed)
            and any(m == p or m.startswith(p + ".") for p in NOT_LOADED)]


def test_polyline_estimate_loads_only_the_pipeline(case):
    rc, modules = _estimate(case, "--joints", "polyline")
    result = json.loads((case / "r.json").read_text())
    assert rc == 0 and [f.get("error") for f in result["frames"]] == [None]
    assert result["frames"][0]["joint_mode"] == "polyline" and result["frames"][0]["joints"]
    assert _unwanted(modules) == []
    # it did run the kernels, compiled ahead of time
    assert {"volcap.pipeline", "volcap.hull._carving_kernel_aot",
            "volcap.matching._ged_kernel_aot"} <= set(modules)


def test_body_estimate_adds_only_the_body_fit(case):
    # the default mode: the body fit's modules and compiled kernels, still no scipy.spatial
    # (its quaternions are numpy's, volcap.body.skeleton), numba or export
    rc, modules = _estimate(case)
    result = json.loads((case / "r.json").read_text())
    assert rc == 0 and [f.get("error") for f in result["frames"]] == [None]
    assert result["frames"][0]["joint_mode"] == "body" and len(result["frames"][0]["joints"]) == 20
    assert _unwanted(modules, ("volcap.body.",)) == []
    assert {"volcap.body.frame", "volcap.body._fit_kernel_aot"} <= set(modules)


def test_progress_bar_only_on_a_terminal():
    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    assert isinstance(progress_bar(3, "estimate", "frame", file=io.StringIO()), NoBar)
    assert isinstance(progress_bar(3, "estimate", "frame", quiet=True, file=Terminal()), NoBar)
    term = Terminal()
    with progress_bar(3, "estimate", "frame", file=term) as bar:
        assert not isinstance(bar, NoBar)
        bar.update(1)
        bar.set_postfix(ok=1, failed=0)
    assert "estimate" in term.getvalue() and "1/3" in term.getvalue()
    with NoBar() as bar:  # the stand-in takes the same calls
        bar.update(2)
        bar.set_postfix(ok=2, failed=0)

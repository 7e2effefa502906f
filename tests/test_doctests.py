"""The ``Examples`` sections of volcap's docstrings run and print what they show.

One test per module of the ``volcap`` package (the library has no module that
needs a display: drawing is Pillow only, rendering lives in ``synth``).
"""

from __future__ import annotations

import doctest
import importlib
import io
import types
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent / "volcap"
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _modules() -> list[str]:
    names = []
    for path in sorted(ROOT.rglob("*.py")):
        parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        names.append(".".join(parts))
    return names


def run_doctests(module) -> tuple[int, int, str]:
    """``(failed, attempted, report)`` of the doctests of ``module``."""
    out = io.StringIO()
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    for test in doctest.DocTestFinder(exclude_empty=True).find(module, module.__name__):
        runner.run(test, out=out.write)
    failed, attempted = runner.summarize(verbose=False)
    return failed, attempted, out.getvalue()


MODULES = _modules()


def test_every_volcap_module_is_collected():
    assert "volcap.hull.carving" in MODULES and "volcap.pipeline" in MODULES
    assert len(MODULES) > 30


@pytest.mark.parametrize("name", MODULES)
def test_doctests(name):
    failed, _, report = run_doctests(importlib.import_module(name))
    assert failed == 0, f"{name}: {failed} failing example(s)\n{report}"


def test_a_wrong_example_is_reported():
    mod = types.ModuleType("fake")
    mod.__doc__ = ">>> 1 + 1\n3\n"
    failed, attempted, report = run_doctests(mod)
    assert (failed, attempted) == (1, 1) and "Expected:" in report

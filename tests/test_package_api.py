"""The package front doors: lazy public names, no import cycles, a light ``import volcap``."""

from __future__ import annotations

import ast
import importlib
import inspect
import json
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest

import volcap

ROOT = Path(volcap.__file__).resolve().parent.parent
PACKAGES = ["volcap", "volcap.hull", "volcap.skeleton", "volcap.matching", "volcap.mgdb",
            "volcap.joints", "volcap.evaluation", "volcap.io"]
MAIN_API = {"Pipeline": "volcap.pipeline", "PipelineConfig": "volcap.pipeline",
            "Volume": "volcap.volume", "thin": "volcap.skeleton.thinning",
            "Skeleton": "volcap.skeleton.skeletonize", "match": "volcap.matching.edit_distance",
            "fit_joints": "volcap.joints.fit", "open_capture": "volcap.io.capture",
            "load_database": "volcap.mgdb.database"}


def _run(code: str) -> str:
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=ROOT, env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})
    assert out.returncode == 0, out.stderr
    return out.stdout


def _modules() -> list[str]:
    return sorted(m.name for m in pkgutil.walk_packages(volcap.__path__, "volcap."))


def test_main_api_comes_from_the_defining_modules():
    assert sorted(volcap.__all__) == sorted(MAIN_API)
    for name, module in MAIN_API.items():
        assert getattr(volcap, name) is getattr(importlib.import_module(module), name)
        assert getattr(volcap, name).__module__ == module


@pytest.mark.parametrize("package", PACKAGES)
def test_public_names_resolve_to_their_definitions(package):
    pkg = importlib.import_module(package)
    assert pkg.__doc__ and "TODO" not in pkg.__doc__ and len(pkg.__doc__) > 200
    assert pkg.__all__, package
    for name in pkg.__all__:
        obj = getattr(pkg, name)
        assert name in dir(pkg)
        if inspect.isfunction(obj) or inspect.isclass(obj):
            # Exported from the module that defines it, not through a re-export.
            assert obj.__module__.startswith(package + "."), (package, name, obj.__module__)
    with pytest.raises(AttributeError, match="no attribute 'not_a_name'"):
        getattr(pkg, "not_a_name")


def test_import_volcap_is_light():
    heavy = ("numba", "scipy", "networkx", "yaml")
    out = _run("import sys, volcap, volcap.cli; "
               f"print(sorted(m for m in {heavy!r} if m in sys.modules))")
    assert out.strip() == "[]"


def test_every_module_imports_first_without_a_cycle():
    # Each module imported first in a clean volcap namespace (third-party modules
    # stay cached), so an import cycle through any package __init__ shows.
    code = f"""
import importlib, json, sys
bad = {{}}
for name in {_modules()!r}:
    for key in [k for k in sys.modules if k == "volcap" or k.startswith("volcap.")]:
        del sys.modules[key]
    try:
        importlib.import_module(name)
    except Exception as exc:
        bad[name] = repr(exc)
print(json.dumps(bad))
"""
    assert json.loads(_run(code).strip().splitlines()[-1]) == {}


def _defined_in(init: Path) -> set[str]:
    names = set()
    for node in ast.parse(init.read_text()).body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.Assign):
            names |= {t.id for t in node.targets if isinstance(t, ast.Name)}
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return names


def test_no_module_imports_names_from_a_package_init():
    # A name an __init__ defines itself (volcap.cli.main) is fine; one it
    # re-exports must be imported from its defining module.
    offenders = []
    for path in sorted((ROOT / "volcap").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if not (isinstance(node, ast.ImportFrom) and node.module
                    and node.module.startswith("volcap")):
                continue
            target = ROOT / node.module.replace(".", "/")
            if (target / "__init__.py").is_file():
                for alias in node.names:
                    if not ((target / f"{alias.name}.py").is_file()
                            or (target / alias.name / "__init__.py").is_file()
                            or alias.name in _defined_in(target / "__init__.py")):
                        offenders.append(f"{path.relative_to(ROOT)}: from {node.module} "
                                         f"import {alias.name}")
    assert offenders == []

"""The architecture rules of the code base, checked on the source (ast, no imports).

Every .py file of ``volcap``, ``synth`` and ``mgdb_tools`` is parsed once. One test
per rule; each failure names the offending file and line. The dependencies run
one way, ``synth -> volcap <- mgdb_tools``; see README "Layout".
"""

from __future__ import annotations

import ast
import re
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
PACKAGES = ("volcap", "synth", "mgdb_tools")

#: Heavy optional third-party modules: the only ones a function may import, so a
#: command that does not need them does not pay for loading them (or for a display).
HEAVY_OPTIONAL = frozenset({"open3d", "pyrender", "OpenGL", "textual", "dask", "distributed",
                            "matplotlib", "skimage"})

#: Project-internal function-level imports allowed in volcap: (file, imported module) -> reason.
FUNCTION_LEVEL_ALLOWED: dict[tuple[str, str], str] = {}
MAX_FUNCTION_LEVEL_INTERNAL = 5

#: Project modules loaded on first use through ``lazy.module("...")`` (volcap/lazy.py):
#: (file, module) -> reason. Counted as an import by every other rule.
LAZY_PROJECT_MODULES: dict[tuple[str, str], str] = {
    ("volcap/pipeline.py", "volcap.body.frame"):
        "only joint_mode='body' fits the body; the module imports scipy.spatial (0.5-1 s)",
    ("volcap/cli/commands/kernels.py", "volcap.aot.build"):
        "numba (about 1 s to import and set up) only for --build, not for the listing",
}

MAX_TOP_LEVEL_MODULES = 12
MAX_LINES = 600

#: A kernel module (``_something_kernel``) is private to its subpackage.
KERNEL = re.compile(r"_\w+_kernel")
TRACKER = re.compile(r"\b(?:issue|ticket|tracker|bug)s?[\s#-]*\d+\b|\bGH-\d+\b", re.IGNORECASE)
#: An upstream bug cited by its address says where to read more; our own numbers do not.
URL = re.compile(r"https?://\S+")


def _tracker_number(line: str) -> bool:
    return bool(TRACKER.search(URL.sub("", line)))
#: A docstring that only stands in for one: "placeholder", "TODO", "TBD", ...
PLACEHOLDER = re.compile(r"^\s*(?:placeholder|todo|tbd|fixme|xxx)\b", re.IGNORECASE)


@dataclass(frozen=True)
class Import:
    """One imported module (or name from a module) of a project file."""

    file: str             # repo-relative path of the importing file
    line: int
    module: str           # absolute module the statement names (``a.b`` of ``from a.b import c``)
    target: str           # the module depended on: ``a.b.c`` if that is a module, else ``a.b``
    name: str | None      # the imported name of ``from a.b import name``, else None
    in_function: bool
    type_checking: bool   # under ``if TYPE_CHECKING:`` (never executed)
    lazy: bool = False    # ``lazy.module("a.b")``: imported on first attribute access


@dataclass(frozen=True)
class Source:
    path: Path
    rel: str
    module: str
    is_package: bool
    text: str
    tree: ast.Module


def _module_name(rel: Path) -> tuple[str, bool]:
    parts = list(rel.with_suffix("").parts)
    if parts[-1] == "__init__":
        return ".".join(parts[:-1]), True
    return ".".join(parts), False


@cache
def sources() -> tuple[Source, ...]:
    out = []
    for pkg in PACKAGES:
        for path in sorted((REPO / pkg).rglob("*.py")):
            rel = path.relative_to(REPO)
            module, is_pkg = _module_name(rel)
            text = path.read_text(encoding="utf-8")
            out.append(Source(path, rel.as_posix(), module, is_pkg, text,
                              ast.parse(text, filename=str(rel))))
    return tuple(out)


@cache
def project_modules() -> dict[str, Source]:
    return {s.module: s for s in sources()}


def _is_project(module: str) -> bool:
    return module.split(".")[0] in PACKAGES


def _resolve(src: Source, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = src.module.split(".")
    if not src.is_package:
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _lazy_module(node: ast.AST) -> str | None:
    """The module named by a ``lazy.module("a.b")`` call (volcap/lazy.py), else None."""
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) \
            and node.func.attr == "module" and isinstance(node.func.value, ast.Name) \
            and node.func.value.id == "lazy" and node.args \
            and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str):
        return node.args[0].value
    return None


def _walk(node: ast.AST, in_function=False, type_checking=False):
    """Yield ``(node, in_function, type_checking)`` for every node below ``node``."""
    for child in ast.iter_child_nodes(node):
        yield child, in_function, type_checking
        fn = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
        tc = type_checking or (isinstance(child, ast.If) and _is_type_checking(child.test))
        yield from _walk(child, fn, tc)


@cache
def imports() -> tuple[Import, ...]:
    mods = project_modules()
    out = []
    for src in sources():
        for node, in_fn, tc in _walk(src.tree):
            if isinstance(node, ast.Import):
                for alias in node.names:
                    out.append(Import(src.rel, node.lineno, alias.name, alias.name, None, in_fn, tc))
            elif isinstance(node, ast.ImportFrom):
                module = _resolve(src, node)
                if module == "__future__":
                    continue
                for alias in node.names:
                    sub = f"{module}.{alias.name}"
                    target = sub if sub in mods else module
                    out.append(Import(src.rel, node.lineno, module, target, alias.name, in_fn, tc))
            elif (lazy := _lazy_module(node)) is not None:
                out.append(Import(src.rel, node.lineno, lazy, lazy, None, in_fn, tc, lazy=True))
    return tuple(out)


def _where(imp: Import) -> str:
    what = imp.module + (f" import {imp.name}" if imp.name else "")
    return f"{imp.file}:{imp.line}: {what}"


def find_cycles(edges: dict[str, list[str]]) -> list[list[str]]:
    """Cycles closed by a depth-first search of ``edges``, each as ``[a, b, ..., a]``."""
    cycles, state, stack = [], {}, []

    def visit(m):  # a node reached again while still on the stack closes a cycle
        state[m] = "grey"
        stack.append(m)
        for n in edges.get(m, ()):
            if state.get(n) == "grey":
                cycles.append(stack[stack.index(n):] + [n])
            elif n not in state:
                visit(n)
        stack.pop()
        state[m] = "black"

    for m in sorted(edges):
        if m not in state:
            visit(m)
    return cycles


# --------------------------------------------------------------------------- rules
def test_no_import_cycle_between_files():
    mods = project_modules()
    edges: dict[str, dict[str, Import]] = {}
    for imp in imports():
        if imp.type_checking or imp.target not in mods:
            continue
        if (imp.file, imp.target) in FUNCTION_LEVEL_ALLOWED:
            continue  # deliberately deferred; listed with its reason
        src = next(s.module for s in sources() if s.rel == imp.file)
        if imp.target != src:
            edges.setdefault(src, {}).setdefault(imp.target, imp)

    cycles = find_cycles({a: sorted(b) for a, b in edges.items()})
    cycles = [" -> ".join(_where(edges[a][b]) for a, b in zip(c, c[1:])) for c in cycles]
    assert not cycles, "import cycles:\n" + "\n".join(cycles)


def _dynamic_imports(src: Source):
    """``importlib.import_module("literal")`` / ``__import__("literal")`` calls."""
    for node in ast.walk(src.tree):
        if isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant) \
                and isinstance(node.args[0].value, str):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
            if name in ("import_module", "__import__"):
                yield node.lineno, node.args[0].value


@pytest.mark.parametrize("package, forbidden", [("volcap", ("synth", "mgdb_tools")),
                                                ("synth", ("mgdb_tools",))])
def test_dependencies_run_one_way(package, forbidden):
    bad = [_where(i) for i in imports()
           if i.file.startswith(package + "/") and i.module.split(".")[0] in forbidden]
    for src in sources():
        if src.rel.startswith(package + "/"):
            bad += [f"{src.rel}:{line}: import_module({mod!r})" for line, mod in _dynamic_imports(src)
                    if mod.split(".")[0] in forbidden]
    assert not bad, f"{package} must not import {' or '.join(forbidden)}:\n" + "\n".join(bad)


@pytest.mark.parametrize("package", PACKAGES)
def test_function_level_imports_only_for_heavy_optional_modules(package):
    bad, internal = [], []
    for imp in imports():
        if not imp.in_function or not imp.file.startswith(package + "/"):
            continue
        top = imp.module.split(".")[0]
        if _is_project(imp.module):
            if imp.file.startswith("volcap/") and (imp.file, imp.target) in FUNCTION_LEVEL_ALLOWED:
                internal.append(_where(imp))
            else:
                bad.append(_where(imp) + "  (project module: import it at the top of the file)")
        elif top not in HEAVY_OPTIONAL:
            bad.append(_where(imp) + "  (not a heavy optional module: import it at the top)")
    assert not bad, f"function-level imports in {package}:\n" + "\n".join(bad)
    assert len(FUNCTION_LEVEL_ALLOWED) <= MAX_FUNCTION_LEVEL_INTERNAL
    assert len(internal) <= MAX_FUNCTION_LEVEL_INTERNAL, "\n".join(internal)


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _kernel_of_own_subpackage(importer: str, module: str) -> bool:
    """``module`` is ``pkg.sub._x_kernel`` and ``importer`` lives in ``pkg.sub``."""
    parent, _, last = module.rpartition(".")
    return bool(KERNEL.fullmatch(last)) and importer.rpartition(".")[0] == parent


def test_no_private_name_imported_from_another_module():
    mods = project_modules()
    bad = []
    for src in sources():
        aliases = {}  # local name -> project module it is bound to
        for imp in (i for i in imports() if i.file == src.rel and _is_project(i.module)):
            if imp.target == src.module:
                continue
            parts = imp.target.split(".")
            private_parts = [p for p in parts if _private(p)]
            if private_parts and not _kernel_of_own_subpackage(src.module, imp.target):
                bad.append(_where(imp) + f"  (private module {private_parts[0]})")
            elif imp.name and _private(imp.name) and f"{imp.module}.{imp.name}" not in mods:
                bad.append(_where(imp) + f"  (private name {imp.name})")
        for node in ast.walk(src.tree):
            if isinstance(node, ast.ImportFrom):
                module = _resolve(src, node)
                for a in node.names:
                    if f"{module}.{a.name}" in mods:
                        aliases[a.asname or a.name] = f"{module}.{a.name}"
            elif isinstance(node, ast.Import):
                for a in node.names:
                    if a.asname and a.name in mods:
                        aliases[a.asname] = a.name
        for node in ast.walk(src.tree):
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) \
                    and node.value.id in aliases and _private(node.attr) \
                    and aliases[node.value.id] != src.module:
                bad.append(f"{src.rel}:{node.lineno}: {node.value.id}.{node.attr}  "
                           f"(private name of {aliases[node.value.id]})")
    assert not bad, "private names used across modules:\n" + "\n".join(bad)


def test_at_most_a_dozen_modules_directly_in_volcap():
    top = sorted(p.name for p in (REPO / "volcap").glob("*.py") if p.name != "__init__.py")
    assert len(top) <= MAX_TOP_LEVEL_MODULES, (
        f"volcap/ holds {len(top)} modules (at most {MAX_TOP_LEVEL_MODULES}): {', '.join(top)}")


def test_no_module_over_the_line_limit():
    bad = [f"{s.rel}:{s.text.count(chr(10)) + 1}: {s.text.count(chr(10))} lines"
           for s in sources() if s.text.count("\n") > MAX_LINES]
    assert not bad, f"modules over {MAX_LINES} lines:\n" + "\n".join(bad)


def test_no_placeholder_docstrings():
    """Every module, class and function docstring says something (or is absent)."""
    bad = []
    for src in sources():
        for node in ast.walk(src.tree):
            if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
                doc = ast.get_docstring(node, clean=True)
                if doc is not None and PLACEHOLDER.match(doc):
                    line = node.body[0].lineno if node.body else getattr(node, "lineno", 1)
                    bad.append(f"{src.rel}:{line}: {doc.splitlines()[0]!r}")
    assert not bad, "placeholder docstrings:\n" + "\n".join(bad)


def test_no_tracker_numbers_in_code():
    bad = [f"{s.rel}:{n}: {line.strip()}" for s in sources()
           for n, line in enumerate(s.text.splitlines(), 1) if _tracker_number(line)]
    assert not bad, ("issue/tracker numbers in code (cite the paper's section or say why):\n"
                     + "\n".join(bad))


def test_lazy_modules_are_bound_at_module_level_and_project_ones_listed():
    """``lazy.module`` is the one deferred-import mechanism: bound at the top of a module
    (a function-level call would be a deferred import in disguise), and a project
    module loaded that way is listed in LAZY_PROJECT_MODULES with its reason."""
    bad = []
    for imp in imports():
        if not imp.lazy:
            continue
        if imp.in_function:
            bad.append(_where(imp) + "  (bind lazy.module(...) at module level)")
        if _is_project(imp.module) and (imp.file, imp.module) not in LAZY_PROJECT_MODULES:
            bad.append(_where(imp) + "  (project module: import it, or list it with a reason)")
    listed = {(i.file, i.module) for i in imports() if i.lazy}
    bad += [f"{f}: lazy {m} listed but not used" for f, m in LAZY_PROJECT_MODULES
            if (f, m) not in listed]
    assert not bad, "lazy.module calls:\n" + "\n".join(bad)


def test_kernels_take_numba_from_volcap_jit():
    """Every compiled kernel gets ``njit`` from volcap.jit, which preloads scipy's BLAS
    tables first (else the first kernel a process runs imports all of scipy.linalg)."""
    # volcap/aot/build.py compiles the kernels ahead of time: numba.pycc and numba's types.
    bad = [_where(i) for i in imports() if i.module.split(".")[0] == "numba"
           and i.file.startswith("volcap/") and i.file not in ("volcap/jit.py", "volcap/aot/build.py")]
    assert not bad, "import numba through volcap.jit:\n" + "\n".join(bad)


def _jit_decorators(tree: ast.AST):
    """``(line, keywords)`` of every ``@njit``/``@numba.njit``/``@jit`` decorator."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for dec in node.decorator_list:
                call = dec if isinstance(dec, ast.Call) else None
                f = dec.func if call else dec
                name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
                if name in ("njit", "jit"):
                    yield dec.lineno, {k.arg: k.value for k in (call.keywords if call else [])}


def test_every_kernel_is_compiled_once_per_installation():
    """``cache=True`` on every compiled function: a second process loads the machine code
    from ``__pycache__`` instead of compiling again (seconds per kernel)."""
    bad = []
    for src in sources():
        for line, kw in _jit_decorators(src.tree):
            cache = kw.get("cache")
            if not (isinstance(cache, ast.Constant) and cache.value is True):
                bad.append(f"{src.rel}:{line}: compiled without cache=True")
    assert not bad, "\n".join(bad)


# ------------------------------------------------------------ the checks can fail
def test_the_rules_see_a_cycle_a_private_import_and_a_deferred_import(tmp_path):
    """The helpers on known bad code: resolution, cycles, private names, functions."""
    code = ("from . import b\nfrom .b import _hidden\nfrom volcap.hull import _carving_kernel\n"
            "def f():\n    import json\n    from volcap import labels\n")
    tree = ast.parse(code)
    src = Source(Path("x"), "volcap/hull/a.py", "volcap.hull.a", False, code, tree)
    froms = [n for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)]
    assert [_resolve(src, n) for n in froms] == ["volcap.hull", "volcap.hull.b", "volcap.hull",
                                                 "volcap"]
    assert _kernel_of_own_subpackage("volcap.hull.carving", "volcap.hull._carving_kernel")
    assert not _kernel_of_own_subpackage("volcap.joints.fit", "volcap.hull._carving_kernel")
    assert not _kernel_of_own_subpackage("volcap.hull.carving", "volcap.hull._helpers")
    assert _private("_hidden") and not _private("__all__")
    in_fn = {n.names[0].name: f for n, f, _ in _walk(tree)
             if isinstance(n, (ast.Import, ast.ImportFrom))}
    assert in_fn == {"b": False, "_hidden": False, "_carving_kernel": False, "json": True,
                     "labels": True}
    assert TRACKER.search("see issue 12") and TRACKER.search("Issue-6 floors")
    assert not TRACKER.search("tissue 3") and not TRACKER.search("section 2.3")
    assert _tracker_number("as in gh-115634") and not _tracker_number(
        "(https://github.com/python/cpython/issues/115634)")
    lazy_calls = [_lazy_module(n) for n in ast.walk(ast.parse(
        'nd = lazy.module("scipy.ndimage")\nx = module("json")\ny = lazy.module(name)\n'))]
    assert [m for m in lazy_calls if m] == ["scipy.ndimage"]
    jitted = ast.parse("@njit\ndef a(): pass\n@njit(cache=True)\ndef b(): pass\n"
                       "@numba.njit(parallel=True)\ndef c(): pass\n@other\ndef d(): pass\n")
    assert [(line, sorted(kw)) for line, kw in _jit_decorators(jitted)] == [
        (1, []), (3, ["cache"]), (5, ["parallel"])]
    assert find_cycles({"a": ["b"], "b": ["c"], "c": ["a"], "d": ["a"]}) == [["a", "b", "c", "a"]]
    assert find_cycles({"a": ["b", "c"], "b": ["c"], "c": []}) == []
    assert PLACEHOLDER.match("Placeholder.") and PLACEHOLDER.match("TODO")
    assert not PLACEHOLDER.match("A placeholder-free doc.") and not PLACEHOLDER.match("Todos: none")

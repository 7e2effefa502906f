"""``volcap bench``: stage timings against peers run side by side in this process.

The speed half of paper section 3.2 (the paper reports per-stage times): carving,
thinning and matching timed against peer implementations (``benchmarks/``,
docs/performance.md).
"""

from __future__ import annotations

import argparse
import json


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print JSON on stdout instead of a table")
    p.add_argument("--repeats", type=int, default=15, help="timed repetitions per stage (median)")
    p.add_argument("--only", default=None,
                   help="comma-separated subset: carving,thinning,matching,synth,end_to_end")
    p.add_argument("--write", metavar="MD", default=None, help="also write the Markdown report here")


def _benchmarks():
    """The repository's ``benchmarks/`` package.

    Not installed as a top-level package on purpose: ``dash`` (pulled in by open3d)
    installs an unrelated top-level ``benchmarks`` into site-packages, so ours is
    loaded from the checkout, first on the path.
    """
    import importlib
    import sys

    from volcap.defaults import REPO_ROOT

    if not (REPO_ROOT / "benchmarks" / "run.py").exists():
        from volcap.cli.tools import CLIError
        raise CLIError(f"{REPO_ROOT}/benchmarks not found: run `volcap bench` from a checkout")
    mod = sys.modules.get("benchmarks")
    if mod is not None and not str(getattr(mod, "__file__", "")).startswith(str(REPO_ROOT)):
        for name in [n for n in sys.modules if n == "benchmarks" or n.startswith("benchmarks.")]:
            del sys.modules[name]
    sys.path.insert(0, str(REPO_ROOT))
    return importlib.import_module("benchmarks.run")


def run(args) -> int:
    bench = _benchmarks()
    collect, markdown_report, text_table = bench.collect, bench.markdown_report, bench.text_table

    only = set(args.only.split(",")) if args.only else None
    report = collect(repeats=args.repeats, only=only)
    if args.json:
        print(json.dumps(report, indent=1))
    else:
        print(text_table(report))
    if args.write:
        from volcap.io.atomic import atomic_write_text
        atomic_write_text(args.write, markdown_report(report))
    return 0

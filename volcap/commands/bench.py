"""``volcap bench``: stage timings against peers run side by side in this process."""

from __future__ import annotations

import argparse
import json


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print JSON on stdout instead of a table")
    p.add_argument("--repeats", type=int, default=15, help="timed repetitions per stage (median)")
    p.add_argument("--only", default=None,
                   help="comma-separated subset: carving,thinning,matching,synth,end_to_end")
    p.add_argument("--write", metavar="MD", default=None, help="also write the Markdown report here")


def run(args) -> int:
    from benchmarks.run import collect, markdown_report, text_table

    only = set(args.only.split(",")) if args.only else None
    report = collect(repeats=args.repeats, only=only)
    if args.json:
        print(json.dumps(report, indent=1))
    else:
        print(text_table(report))
    if args.write:
        from ..atomic import atomic_write_text
        atomic_write_text(args.write, markdown_report(report))
    return 0

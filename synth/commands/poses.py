"""``synth poses``: the pose library as a table (name, topology class, description)."""

from __future__ import annotations

import argparse

from synth.poses import load_library


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--library", metavar="YAML", default=None,
                        help="pose library file (default: the packaged synth/poses/library.yaml)")


def run(args) -> int:
    library = load_library(args.library)
    rows = [(p.name, p.topology or "-", p.description) for p in library.values()]
    w0 = max(len("name"), *(len(r[0]) for r in rows))
    w1 = max(len("topology"), *(len(r[1]) for r in rows))
    print(f"{'name':<{w0}}  {'topology':<{w1}}  description")
    for name, topo, desc in rows:
        print(f"{name:<{w0}}  {topo:<{w1}}  {desc}")
    print(f"({len(rows)} poses, {len({r[1] for r in rows})} topology classes)")
    return 0

"""``mgdb stats DB [--json]``: topologies, label counts and attribute ranges."""

from __future__ import annotations

import json

from volcap.mgdb.database import load_database
from volcap.mgdb.ops import database_stats


def add_arguments(parser):
    parser.add_argument("db", metavar="DB", help="database directory")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def run(args) -> int:
    s = database_stats(load_database(args.db))
    if args.json:
        print(json.dumps(s, indent=2))
        return 0
    print(f"{s['name']}: {s['n_graphs']} graphs, {s['n_topologies']} topologies "
          f"(k1={s['k1']:g}, k2={s['k2']:g}); " +
          ", ".join(f"{k} {v}" for k, v in s["provenance"].items()))
    print("\ntopology                                   graphs")
    for name, n in s["topologies"].items():
        print(f"  {name:<40} {n:>6}")
    print("\nlabel               count   length min-max   volume min-max")
    for name, d in s["labels"].items():
        print(f"  {name:<17} {d['count']:>5}   {d['length'][0]:.3f}-{d['length'][1]:.3f}"
              f"      {d['volume'][0]:.3f}-{d['volume'][1]:.3f}")
    return 0

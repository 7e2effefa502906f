"""``mgdb stats DB [--json]``: topologies, label counts and attribute ranges."""

from __future__ import annotations

import json


def add_arguments(parser):
    parser.add_argument("db", metavar="DB", help="database directory")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def database_stats(db) -> dict:
    """Summary of a loaded :class:`volcap.mgdb.database.Database` as plain data.

    Keys: ``name``, ``n_graphs``, ``n_topologies``, ``topologies`` (name ->
    count), ``labels`` (label -> {count, length: [min, max], volume: [min, max]}),
    ``provenance`` (kind -> count), ``k1``, ``k2``.
    """
    topo: dict[str, int] = {}
    labels: dict[str, dict] = {}
    kinds: dict[str, int] = {}
    for m in db.graphs.values():
        topo[m.topology] = topo.get(m.topology, 0) + 1
        kind = str(m.provenance.get("kind", "?"))
        kinds[kind] = kinds.get(kind, 0) + 1
        for _, d in m.graph.nodes(data=True):
            s = labels.setdefault(d["label"], {"count": 0, "length": [1.0, 0.0], "volume": [1.0, 0.0]})
            s["count"] += 1
            for k in ("length", "volume"):
                s[k] = [min(s[k][0], d[k]), max(s[k][1], d[k])]
    return {"name": db.name, "n_graphs": len(db.graphs), "n_topologies": len(topo),
            "topologies": dict(sorted(topo.items(), key=lambda kv: (-kv[1], kv[0]))),
            "labels": dict(sorted(labels.items())), "provenance": dict(sorted(kinds.items())),
            "k1": db.k1, "k2": db.k2}


def run(args) -> int:
    from volcap.mgdb.database import load_database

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

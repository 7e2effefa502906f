"""``mgdb merge A B --out C``: merge two databases into a new one.

Entries identical apart from their id are stored once; an id used by both
inputs for different entries keeps A's entry and renames B's deterministically
to ``<id>-b``, ``<id>-b2``, ... Both inputs must use the same ``k1``, ``k2`` and ``k3``
(costs are not comparable otherwise).
"""

from __future__ import annotations

import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

from volcap.cli.tools import CLIError


def add_arguments(parser):
    parser.add_argument("a", metavar="A", help="first database (its ids win)")
    parser.add_argument("b", metavar="B", help="second database")
    parser.add_argument("--out", required=True, metavar="C", help="new database directory")
    parser.add_argument("--name", help="name of the merged database (default: A's name)")


@dataclass(frozen=True)
class MergeReport:
    n_from_a: int
    n_from_b: int
    deduplicated: tuple
    renamed: tuple  # (old id in B, new id)


def merge_databases(a, b, out, name: str | None = None) -> MergeReport:
    """Merge databases ``a`` and ``b`` into the new directory ``out``.

    The output is built in a temporary sibling directory and renamed into place,
    so a failure never leaves a half-merged database.
    """
    from volcap.mgdb.database import ModelGraph, create_database, load_database, write_graph

    da, db_ = load_database(a), load_database(b)
    if (da.k1, da.k2, da.k3) != (db_.k1, db_.k2, db_.k3):
        raise CLIError(f"matching parameters differ: {a} has k1={da.k1:g}, k2={da.k2:g}, "
                       f"k3={da.k3:g}; {b} has k1={db_.k1:g}, k2={db_.k2:g}, k3={db_.k3:g}")
    out = Path(out)
    if out.exists():
        raise CLIError(f"{out}: already exists")
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        desc = f"merge of {da.name} and {db_.name}"
        create_database(tmp, name or da.name, desc, da.k1, da.k2, k3=da.k3)
        merged = dict(da.graphs)
        dedup, renamed = [], []
        for gid in sorted(db_.graphs):
            m = db_.graphs[gid]
            if any(m.same_content(x) for x in merged.values()):
                dedup.append(gid)
                continue
            new = gid
            if new in merged:
                new, k = f"{gid}-b", 2
                while new in merged or new in db_.graphs:
                    new, k = f"{gid}-b{k}", k + 1
                renamed.append((gid, new))
            merged[new] = ModelGraph(new, m.topology, m.provenance, m.graph)
        for m in merged.values():
            write_graph(tmp, m)
        (tmp / ".mgdb.lock").unlink(missing_ok=True)
        tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return MergeReport(len(da.graphs), len(db_.graphs) - len(dedup), tuple(dedup), tuple(renamed))


def run(args) -> int:
    r = merge_databases(args.a, args.b, args.out, args.name)
    print(f"merged {r.n_from_a} + {r.n_from_b} graphs into {args.out}"
          f" ({len(r.deduplicated)} duplicates dropped, {len(r.renamed)} renamed)")
    for old, new in r.renamed:
        print(f"  renamed {old} -> {new}")
    return 0

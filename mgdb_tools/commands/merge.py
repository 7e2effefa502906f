"""``mgdb merge A B --out C``: merge two databases into a new one (or into A: ``--out A``).

Entries identical apart from their id are stored once; an id used by both
inputs for different entries keeps A's entry and renames B's deterministically
to ``<id>-b``, ``<id>-b2``, ... (:func:`volcap.mgdb.ops.merge_databases`).
"""

from __future__ import annotations

from volcap.mgdb.ops import merge_databases


def add_arguments(parser):
    parser.add_argument("a", metavar="A", help="first database (its ids win)")
    parser.add_argument("b", metavar="B", help="second database")
    parser.add_argument("--out", required=True, metavar="C",
                        help="new database directory, or A to merge B into A (under A's lock)")
    parser.add_argument("--name", help="name of a new merged database (default: A's name)")
    parser.add_argument("--wait", metavar="SECONDS", type=float, nargs="?", const=float("inf"),
                        default=0.0, help="with --out A: wait for A if another writer holds it")


def run(args) -> int:
    r = merge_databases(args.a, args.b, args.out, args.name, timeout=args.wait)
    print(f"merged {r.n_from_a} + {r.n_from_b} graphs into {args.out}"
          f" ({len(r.deduplicated)} duplicates dropped, {len(r.renamed)} renamed)")
    for old, new in r.renamed:
        print(f"  renamed {old} -> {new}")
    return 0

"""``mgdb show ID --db DB [--png OUT]``: one model graph as text (and a PNG drawing)."""

from __future__ import annotations

from volcap.cli.tools import CLIError


def add_arguments(parser):
    parser.add_argument("id", metavar="ID", help="graph id")
    parser.add_argument("--db", required=True, metavar="DB", help="database directory")
    parser.add_argument("--png", metavar="OUT", help="also write a node-link drawing (PNG)")


def run(args) -> int:
    from mgdb_tools.textview import graph_text, render_graph_png
    from volcap.mgdb.database import load_database

    db = load_database(args.db)
    if args.id not in db.graphs:
        raise CLIError(f"{args.db}: no graph {args.id!r}")
    m = db.graphs[args.id]
    print(f"{m.id}  topology {m.topology}  cycle rank {m.cycle_rank}")
    print("provenance: " + ", ".join(f"{k}={v}" for k, v in m.provenance.items()))
    print(graph_text(m.graph))
    if args.png:
        render_graph_png(m.graph, args.png, title=f"{m.id}: {m.topology}")
        print(f"wrote {args.png}")
    return 0

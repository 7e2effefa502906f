"""``mgdb show ID --db DB [--png OUT]``: one model graph as text (and a PNG drawing)."""

from __future__ import annotations

from mgdb_tools.textview import graph_text
from volcap.cli.tools import CLIError
from volcap.mgdb.database import load_database
from volcap.plots import graph_figure


def add_arguments(parser):
    parser.add_argument("id", metavar="ID", help="graph id")
    parser.add_argument("--db", required=True, metavar="DB", help="database directory")
    parser.add_argument("--png", metavar="OUT", help="also write a node-link drawing (PNG)")


def _loops_text(m) -> str:
    """The skeleton's loop count and where it comes from."""
    if "cycle_rank" in m.graph.graph:
        return f"{m.cycle_rank} (stored cycle_rank)"
    if m.cycle_rank is not None:
        return f"{m.cycle_rank} (the /c{m.cycle_rank} of the topology name)"
    return "unknown (no cycle_rank stored, the topology name does not end in /c<loops>)"


def run(args) -> int:
    db = load_database(args.db)
    if args.id not in db.graphs:
        raise CLIError(f"{args.db}: no graph {args.id!r}")
    m = db.graphs[args.id]
    print(f"{m.id}  topology {m.topology}")
    print(f"skeleton loops: {_loops_text(m)}")
    print(f"branch graph: {m.graph.number_of_nodes()} branches, {m.graph.number_of_edges()} "
          "adjacencies (branches meeting at a junction are all adjacent to each other)")
    print("provenance: " + ", ".join(f"{k}={v}" for k, v in m.provenance.items()))
    print(graph_text(m.graph))
    if args.png:
        graph_figure(m.graph, args.png, title=f"{m.id}: {m.topology}")
        print(f"wrote {args.png}")
    return 0

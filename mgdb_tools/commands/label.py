"""``mgdb label ID --db DB --set NODE=LABEL ...``: relabel nodes, rewrite atomically."""

from __future__ import annotations

from volcap.cli.tools import CLIError


def add_arguments(parser):
    parser.add_argument("id", metavar="ID", help="graph id")
    parser.add_argument("--db", required=True, metavar="DB", help="database directory")
    parser.add_argument("--set", dest="assignments", action="append", required=True,
                        metavar="NODE=LABEL", help="new Table 1 label of a node (repeatable)")
    parser.add_argument("--topology", help="also set the topology class name")


def _node_key(text, nodes):
    for n in nodes:
        if str(n) == text:
            return n
    raise CLIError(f"no node {text!r} (nodes: {', '.join(str(n) for n in nodes)})")


def run(args) -> int:
    from volcap.labels import LABEL_NAMES
    from volcap.mgdb.database import load_database, relabel, write_graph

    db = load_database(args.db)
    if args.id not in db.graphs:
        raise CLIError(f"{args.db}: no graph {args.id!r}")
    model = db.graphs[args.id]
    changes = {}
    for item in args.assignments:
        node, sep, lab = item.partition("=")
        if not sep:
            raise CLIError(f"--set {item!r}: expected NODE=LABEL")
        lab = lab.strip().upper()
        if lab not in db.labels:
            raise CLIError(f"--set {item!r}: unknown label {lab!r} (valid: {', '.join(LABEL_NAMES)})")
        changes[_node_key(node.strip(), list(model.graph.nodes))] = lab
    write_graph(args.db, relabel(model, changes, args.topology))
    print(f"{args.id}: " + ", ".join(f"{n}={lab}" for n, lab in changes.items()))
    return 0

"""``mgdb label ID --db DB --set NODE=LABEL ...``: relabel nodes, rewrite atomically."""

from __future__ import annotations

from volcap.cli.tools import CLIError
from volcap.mgdb.ops import relabel_entry


def add_arguments(parser):
    parser.add_argument("id", metavar="ID", help="graph id")
    parser.add_argument("--db", required=True, metavar="DB", help="database directory")
    parser.add_argument("--set", dest="assignments", action="append", required=True,
                        metavar="NODE=LABEL", help="new Table 1 label of a node (repeatable)")
    parser.add_argument("--topology", help="set the topology class name (default: the signature "
                                           "of the new labels)")
    parser.add_argument("--wait", metavar="SECONDS", type=float, nargs="?", const=float("inf"),
                        default=0.0, help="wait for a database another writer holds "
                                          "(default: refuse at once)")


def run(args) -> int:
    changes = {}
    for item in args.assignments:
        node, sep, lab = item.partition("=")
        if not sep:
            raise CLIError(f"--set {item!r}: expected NODE=LABEL")
        changes[node.strip()] = lab.strip().upper()
    model = relabel_entry(args.db, args.id, changes, args.topology, timeout=args.wait)
    print(f"{args.id}: " + ", ".join(f"{n}={lab}" for n, lab in changes.items())
          + f"; topology {model.topology}")
    return 0

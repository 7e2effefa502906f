"""``mgdb remove ID --db DB``: delete one model graph (under the database lock)."""

from __future__ import annotations

from volcap.mgdb.ops import remove_entry


def add_arguments(parser):
    parser.add_argument("id", metavar="ID", help="graph id")
    parser.add_argument("--db", required=True, metavar="DB", help="database directory")
    parser.add_argument("--wait", metavar="SECONDS", type=float, nargs="?", const=float("inf"),
                        default=0.0, help="wait for a database another writer holds "
                                          "(default: refuse at once)")


def run(args) -> int:
    remove_entry(args.db, args.id, timeout=args.wait)
    print(f"removed {args.id}")
    return 0

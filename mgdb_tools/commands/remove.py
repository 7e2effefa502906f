"""``mgdb remove ID --db DB``: delete one model graph (under the database lock)."""

from __future__ import annotations

from volcap.cli.tools import CLIError


def add_arguments(parser):
    parser.add_argument("id", metavar="ID", help="graph id")
    parser.add_argument("--db", required=True, metavar="DB", help="database directory")


def run(args) -> int:
    from volcap.mgdb.database import load_database, remove_graph

    load_database(args.db)  # refuse to edit a database that does not validate
    try:
        remove_graph(args.db, args.id)
    except KeyError as exc:
        raise CLIError(exc.args[0]) from None
    print(f"removed {args.id}")
    return 0

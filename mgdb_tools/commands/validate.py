"""``mgdb validate DB``: print every ``file: key: problem`` line; exit 1 if any."""

from __future__ import annotations

from volcap.mgdb.database import load_database
from volcap.mgdb.schema import MGDBError


def add_arguments(parser):
    parser.add_argument("db", metavar="DB", help="database directory")


def run(args) -> int:
    # Always the YAML files, never the index; each read once.
    try:
        db = load_database(args.db, use_index=False)
    except MGDBError as exc:
        for p in exc.problems:
            print(p)
        print(f"{len(exc.problems)} problem(s) in {args.db}")
        return 1
    print(f"ok: {len(db.graphs)} graphs")
    return 0

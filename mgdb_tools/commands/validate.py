"""``mgdb validate DB``: print every ``file: key: problem`` line; exit 1 if any."""

from __future__ import annotations


def add_arguments(parser):
    parser.add_argument("db", metavar="DB", help="database directory")


def run(args) -> int:
    from volcap.mgdb.database import load_database, validate_database

    problems = validate_database(args.db)
    if problems:
        for p in problems:
            print(p)
        print(f"{len(problems)} problem(s) in {args.db}")
        return 1
    print(f"ok: {len(load_database(args.db).graphs)} graphs")
    return 0

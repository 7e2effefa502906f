"""``mgdb review QUEUE_DIR --db DB_DIR [--reviewer NAME]``: the terminal review UI."""

from __future__ import annotations

import sys

from mgdb_tools.review.app import ReviewApp
from mgdb_tools.review.state import ReviewSession
from volcap.cli.tools import CLIError


def add_arguments(parser):
    parser.add_argument("queue", metavar="QUEUE_DIR", help="queue written by `mgdb queue`")
    parser.add_argument("--db", required=True, metavar="DB_DIR", help="database to add accepted graphs to")
    parser.add_argument("--reviewer", default=None, help="name recorded with every decision (default: login)")


def run(args) -> int:
    # Opened before the UI starts: a held lock or a broken queue is a one-line error.
    session = ReviewSession(args.queue, args.db, args.reviewer)
    if not session.items:
        session.close()
        raise CLIError(f"{args.queue}: the queue has no graphs")
    app = ReviewApp(session)
    try:
        app.run()
    finally:
        session.close()
    n = len(session.items)
    print(f"{session.n_decided} of {n} graphs decided; journal {session.journal_path}")
    if app.return_code:
        # Textual has printed the traceback; every decision before it is in the journal.
        print(f"mgdb review: the review app stopped on an error (exit code {app.return_code})",
              file=sys.stderr)
        return 1
    return 0

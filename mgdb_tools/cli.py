"""``mgdb``: author, review and maintain a Model Graph Database."""

from __future__ import annotations

from volcap.cli.tools import dispatch

#: The top-level ``--help`` text (plain: argparse prints it as is).
DESCRIPTION = "mgdb: author, review and maintain a Model Graph Database."

COMMANDS = {
    "generate": "generate labelled entries from synthetic poses",
    "queue": "turn captured frames into a queue of graphs awaiting labels",
    "coverage": "which frames the database covers: true class present, cost, labels right",
    "select": "a minimal subset of a database that keeps label accuracy on frames",
    "fit-costs": "fit the matching weights k1, k2, k3 to part-label accuracy on frames",
    "review": "label queued graphs in a terminal UI",
    "validate": "check a database; print file: key: problem lines",
    "stats": "topologies, label counts and attribute ranges",
    "show": "print one model graph (and optionally a PNG)",
    "label": "set node labels of one model graph",
    "merge": "merge two databases into a new one",
    "remove": "remove one model graph",
}


def main(argv=None) -> int:
    return dispatch("mgdb", DESCRIPTION, "mgdb_tools", COMMANDS, argv)


if __name__ == "__main__":
    raise SystemExit(main())

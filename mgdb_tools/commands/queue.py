"""``mgdb queue CAPTURE_DIR --out QUEUE_DIR [--frames ...] [--db DB]``."""

from __future__ import annotations

import sys

from volcap.cli.tools import CLIError


def add_arguments(parser):
    parser.add_argument("capture", metavar="CAPTURE_DIR", help="capture directory")
    parser.add_argument("--out", required=True, metavar="QUEUE_DIR", help="queue directory")
    parser.add_argument("--frames", default="all",
                        help="frames: all, 3,5,9 or START:STOP:STEP (default: all)")
    parser.add_argument("--db", metavar="DB", default=None,
                        help="database for the matcher's top-3 suggestions")
    parser.add_argument("-k", type=int, default=3, help="suggestions per graph")


def run(args) -> int:
    from mgdb_tools.queue import build_queue
    from volcap.io.capture import open_capture, parse_frames
    from volcap.mgdb.database import load_database

    db = load_database(args.db) if args.db else None
    capture = open_capture(args.capture)
    frames = parse_frames(args.frames, capture.frames)
    if not frames:
        raise CLIError(f"{args.capture}: no frames selected by --frames {args.frames!r}")
    q = build_queue(args.capture, args.out, frames, db, k=args.k,
                    progress=lambda line: print(line, file=sys.stderr))
    print(f"{args.out}: {len(q.items)} graphs queued")
    return 0

"""``mgdb queue CAPTURE_DIR --out QUEUE_DIR [--result RESULT.json] [--frames ...] [--db DB]``."""

from __future__ import annotations

import sys

from mgdb_tools.queue import build_queue, queue_from_result
from volcap.cli.tools import CLIError
from volcap.evaluation.metrics import load_result
from volcap.io.capture import open_capture, parse_frames
from volcap.mgdb.database import load_database


def add_arguments(parser):
    parser.add_argument("capture", metavar="CAPTURE_DIR", help="capture directory")
    parser.add_argument("--out", required=True, metavar="QUEUE_DIR", help="queue directory")
    parser.add_argument("--result", metavar="RESULT.json", default=None,
                        help="queue the graphs and matches of this `volcap estimate` output "
                             "instead of running the pipeline and the matcher again")
    parser.add_argument("--frames", default="all",
                        help="frames: all, 3,5,9 or START:STOP:STEP (default: all)")
    parser.add_argument("--db", metavar="DB", default=None,
                        help="database for the matcher's top-k suggestions (with --result: "
                             "labels the estimate's runner-up models)")
    parser.add_argument("-k", type=int, default=3, help="suggestions per graph")


def run(args) -> int:
    db = load_database(args.db) if args.db else None
    capture = open_capture(args.capture)
    say = lambda line: print(line, file=sys.stderr)  # noqa: E731
    if args.result:
        result = load_result(args.result)
        available = [fr["frame"] for fr in result["frames"]]
        frames = parse_frames(args.frames, available)
        if not frames:
            raise CLIError(f"{args.result}: no frames selected by --frames {args.frames!r}")
        q = queue_from_result(args.out, args.capture, result, db, frames=frames, k=args.k,
                              progress=say)
    else:
        frames = parse_frames(args.frames, capture.frames)
        if not frames:
            raise CLIError(f"{args.capture}: no frames selected by --frames {args.frames!r}")
        q = build_queue(args.capture, args.out, frames, db, k=args.k, progress=say)
    print(f"{args.out}: {len(q.items)} graphs queued")
    return 0

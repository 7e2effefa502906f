"""``mgdb queue CAPTURE_DIR --out QUEUE_DIR [--result RESULT.json] [--frames ...] [--db DB]
[--select uncertain|random --budget N]``."""

from __future__ import annotations

import sys

from tqdm import tqdm

from mgdb_tools.queue import (
    build_queue,
    graph_from_record,
    queue_from_result,
    queue_results,
)
from mgdb_tools.uncertainty import (
    CRITERIA,
    FrameScore,
    score_graph,
    score_record,
    select_frames,
)
from volcap.cli.tools import CLIError
from volcap.evaluation.metrics import load_result
from volcap.io.capture import open_capture, parse_frames
from volcap.mgdb.database import load_database
from volcap.pipeline import Pipeline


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
    parser.add_argument("--select", choices=CRITERIA, default=None,
                        help="queue only --budget frames: the matcher's least certain first "
                             "(ratio of the best cost to the best other class's, near 1 first; "
                             "near-duplicate graphs skipped); margin (lowest first) and cost "
                             "(highest first) are the plain criteria; random: a sample")
    parser.add_argument("--budget", type=int, default=None, metavar="N",
                        help="number of frames --select picks")
    parser.add_argument("--seed", type=int, default=0, help="seed of --select random")


def _say(line: str) -> None:
    print(line, file=sys.stderr)


def _selected(args, scores, graphs, db):
    weights = dict(k1=db.k1, k2=db.k2, k3=db.k3) if db is not None else {}
    picked = select_frames(scores, args.budget, args.select, graphs=graphs, seed=args.seed,
                           **weights)
    for rank, s in enumerate(picked, 1):
        _say(f"  {rank:3d}. frame {s.frame}: cost {s.cost:.3f}, other class {s.other_cost:.3f}, "
             f"ratio {s.ratio:.2f}")
    return picked


def run(args) -> int:
    if (args.select is None) != (args.budget is None):
        raise CLIError("--select and --budget go together")
    if args.select not in (None, "random") and not args.db and not args.result:
        raise CLIError(f"--select {args.select} needs the matcher: give --db DB (or --result)")
    db = load_database(args.db) if args.db else None
    capture = open_capture(args.capture)
    if args.result:
        result = load_result(args.result)
        available = [fr["frame"] for fr in result["frames"]]
        frames = parse_frames(args.frames, available)
        if not frames:
            raise CLIError(f"{args.result}: no frames selected by --frames {args.frames!r}")
        if args.select:
            recs = {int(r["frame"]): r for r in result["frames"] if int(r["frame"]) in set(frames)}
            scores = [s for s in (score_record(r, db) for r in recs.values()) if s is not None]
            graphs = {f: graph_from_record(r) for f, r in recs.items() if "branches" in r}
            frames = [s.frame for s in _selected(args, scores, graphs, db)]
        q = queue_from_result(args.out, args.capture, result, db, frames=frames, k=args.k,
                              progress=_say)
    else:
        frames = parse_frames(args.frames, capture.frames)
        if not frames:
            raise CLIError(f"{args.capture}: no frames selected by --frames {args.frames!r}")
        if args.select:
            pipe = Pipeline(capture.rig, None)
            graphs = {}
            for f in tqdm(frames, desc="skeletons", unit="frame", file=sys.stderr):
                try:
                    graphs[f] = pipe.skeleton(capture.masks(f)).graph
                except Exception as exc:  # one bad frame must not lose the others
                    _say(f"frame {f}: failed: {type(exc).__name__}: {exc}")
            if args.select != "random":
                scores = [score_graph(f, g, db) for f, g in graphs.items()]
            else:
                scores = [score_graph(f, g, db) if db is not None else _unscored(f)
                          for f, g in graphs.items()]
            picked = _selected(args, scores, graphs, db)
            q = queue_results(args.out, args.capture, [(s.frame, graphs[s.frame]) for s in picked],
                              db, k=args.k)
        else:
            q = build_queue(args.capture, args.out, frames, db, k=args.k, progress=_say)
    print(f"{args.out}: {len(q.items)} graphs queued")
    return 0


def _unscored(frame) -> FrameScore:
    return FrameScore(int(frame), float("nan"), float("nan"), float("nan"), float("nan"))

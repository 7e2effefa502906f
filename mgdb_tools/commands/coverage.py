"""``mgdb coverage DB SOURCE... [--frames F] [--json] [--png OUT.png]`` (section 2.3.2b)."""

from __future__ import annotations

import json
import sys

from tqdm import tqdm

from volcap.io.atomic import atomic_write_text
from volcap.io.jsonsafe import json_safe
from volcap.labels import canonical_topology
from volcap.mgdb.database import load_database

from ..candidates import rank_all
from ..coverage import coverage_png, format_coverage, frame_coverage, summarise_coverage
from ..sourceargs import add_source_arguments, cases_from_args


def add_arguments(p):
    p.add_argument("db", metavar="DB", help="database directory")
    add_source_arguments(p)
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.add_argument("--out", metavar="REPORT.json", default=None, help="also write the JSON report")
    p.add_argument("--png", metavar="OUT.png", default=None,
                   help="histogram of best-match costs, covered vs not covered")
    p.add_argument("--summary-only", action="store_true", help="no per-frame lines")


def run(args) -> int:
    db = load_database(args.db)
    cases = cases_from_args(args)
    bar = tqdm(total=len(cases), desc="match", unit="frame", file=sys.stderr,
               disable=True if args.quiet else None)
    ranked = rank_all(cases, db, k=2, progress=lambda i, n, c: bar.update(1))
    bar.close()
    topos = {canonical_topology(m.topology) for m in db.graphs.values()}
    frames = [frame_coverage(fc, topos) for fc in ranked]
    summary = summarise_coverage(frames, db=str(args.db), n_entries=len(db.graphs),
                                 n_topologies=len(topos))
    report = {"summary": summary, "frames": [f.to_dict() for f in frames]}
    if args.out:
        atomic_write_text(args.out, json.dumps(json_safe(report), indent=1) + "\n")
    if args.png:
        coverage_png(frames, args.png, title=f"coverage of {args.db}")
    if args.json:
        print(json.dumps(json_safe(report), indent=1))
    else:
        print(format_coverage(frames, summary, per_frame=not args.summary_only))
    return 0

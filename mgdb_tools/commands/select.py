"""``mgdb select DB --out SMALL (--size N | --max-loss X) --on SOURCE...`` (paper 4, MGDB optimisation)."""

from __future__ import annotations

import sys
from datetime import UTC, datetime

from tqdm import tqdm

from volcap.cli.tools import CLIError
from volcap.io.atomic import atomic_write_text
from volcap.mgdb.database import load_database

from ..candidates import pooled_accuracy, rank_all
from ..select import (
    OBJECTIVES,
    curve_png,
    curve_table,
    greedy_select,
    prefix_for_loss,
    write_subset,
)
from ..sourceargs import add_source_arguments, cases_from_args


def add_arguments(p):
    p.add_argument("db", metavar="DB", help="database to select from")
    p.add_argument("--out", required=True, metavar="SMALL", help="new database directory")
    size = p.add_mutually_exclusive_group(required=True)
    size.add_argument("--size", type=int, metavar="N", help="keep N entries")
    size.add_argument("--max-loss", type=float, metavar="POINTS",
                      help="fewest entries within POINTS percentage points of the full "
                           "database's part-label accuracy on the frames")
    add_source_arguments(p, option="--on")
    p.add_argument("-k", type=int, default=30, metavar="K",
                   help="candidates ranked per frame in the full database (default 30)")
    p.add_argument("--objective", choices=OBJECTIVES, default="labels",
                   help="labels: part-label accuracy (default); labels+topology: a frame's "
                        "voxels count only when the matched class is right too")
    p.add_argument("--png", metavar="CURVE.png", default=None, help="accuracy vs size plot")
    p.add_argument("--table", metavar="CURVE.tsv", default=None,
                   help="write the whole curve: size, accuracy (tab-separated)")


def run(args) -> int:
    if args.size is not None and args.size < 1:
        raise CLIError(f"--size: expected a positive number, got {args.size}")
    if args.max_loss is not None and not args.max_loss >= 0:
        raise CLIError(f"--max-loss: expected a number >= 0, got {args.max_loss}")
    if args.k < 1:
        raise CLIError(f"-k: expected a positive number, got {args.k}")
    db = load_database(args.db)
    cases = [c for c in cases_from_args(args) if c.in_view and c.graph is not None]
    if not cases:
        raise CLIError("no frame inside the field of view with a skeleton graph to select on")
    bar = tqdm(total=len(cases), desc="rank", unit="frame", file=sys.stderr,
               disable=True if args.quiet else None)
    ranked = rank_all(cases, db, k=args.k, progress=lambda i, n, c: bar.update(1))
    bar.close()
    sel = greedy_select(ranked, objective=args.objective)
    n = min(args.size, len(sel.order)) if args.size is not None else prefix_for_loss(sel, args.max_loss)
    if n == 0:
        raise CLIError("no entry of the database labels any voxel of these frames right")
    ids = sorted(sel.order[:n])
    note = {"from": str(args.db), "sources": [str(s) for s in args.sources],
            "frames": len(cases), "algorithm": f"greedy forward selection, lazy (CELF), top-{args.k}",
            "objective": args.objective,
            "size": n, "predicted_accuracy": round(sel.accuracy[n - 1], 5),
            "full_accuracy": round(sel.full_accuracy, 5),
            "date": datetime.now(UTC).isoformat(timespec="seconds")}
    write_subset(args.db, ids, args.out, note=note)
    small = load_database(args.out)
    measured = pooled_accuracy(rank_all(cases, small, k=2))
    what = "part-label accuracy" if args.objective == "labels" else "labels with the right class"
    print(f"{args.db}: {len(db.graphs)} entries, {what} {100 * sel.full_accuracy:.2f} % "
          f"on {len(cases)} frames ({sel.total_voxels} skeleton voxels)")
    print(f"greedy forward selection (lazy: {sel.evaluations} gain evaluations for "
          f"{len(sel.order)} steps over {len({c.model_id for fc in ranked for c in fc.candidates})} candidates)")
    print(f"{'entries':>8}  {'accuracy':>9}  {'loss':>7}")
    for size, acc in curve_table(sel):
        print(f"{size:8d}  {100 * acc:8.2f} %  {100 * (sel.full_accuracy - acc):+6.2f}")
    print(f"{args.out}: {n} entries, {what} {100 * sel.accuracy[n - 1]:.2f} % predicted; "
          f"part-label accuracy {100 * measured:.2f} % measured with the matcher")
    if args.table:
        atomic_write_text(args.table, "entries\taccuracy\n" + "".join(
            f"{i + 1}\t{a:.6f}\n" for i, a in enumerate(sel.accuracy)))
    if args.png:
        curve_png(sel, args.png, db_size=len(db.graphs), chosen=n, title=f"mgdb select {args.db}")
    return 0

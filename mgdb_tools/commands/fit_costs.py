"""``mgdb fit-costs DB --on SOURCE... [--objective labels|extremities]`` (paper 2.3.2c, 4)."""

from __future__ import annotations

import sys
from datetime import UTC, datetime

import yaml
from tqdm import tqdm

from volcap.cli.tools import CLIError
from volcap.io.atomic import atomic_write_text
from volcap.mgdb.database import load_database, read_header
from volcap.mgdb.lock import DatabaseLock

from ..candidates import pooled_accuracy, rank_all
from ..costfit import OBJECTIVES, fit_costs
from ..sourceargs import add_source_arguments, cases_from_args


def add_arguments(p):
    p.add_argument("db", metavar="DB", help="database whose mgdb.yaml matching: weights are fitted")
    add_source_arguments(p, option="--on", required=False)
    p.add_argument("--objective", choices=OBJECTIVES, default="labels",
                   help="maximise part-label accuracy (default) or minimise the mean "
                        "extremity error")
    p.add_argument("--dry-run", action="store_true", help="report, do not write mgdb.yaml")
    p.add_argument("--paper", action="store_true",
                   help="write the paper's weights k1 = k2 = 1, k3 = 0 (no fitting, no --on)")
    p.add_argument("--wait", metavar="SECONDS", type=float, nargs="?", const=float("inf"),
                   default=0.0, help="wait for a database another writer holds")


def _write_weights(db_path, k1: float, k2: float, k3: float, provenance: dict, wait: float) -> None:
    lock = DatabaseLock(db_path, role="writer", timeout=wait)
    lock.acquire()
    try:
        header = dict(read_header(db_path))
        header["matching"] = {"k1": float(k1), "k2": float(k2), "k3": float(k3),
                              "fitted": provenance}
        atomic_write_text(f"{db_path}/mgdb.yaml",
                          yaml.safe_dump(header, sort_keys=False, default_flow_style=None))
    finally:
        lock.release()


def _pct(x: float) -> str:
    return f"{100 * x:.2f} %"


def run(args) -> int:
    now = datetime.now(UTC).isoformat(timespec="seconds")
    if args.paper:
        if args.sources:
            raise CLIError("--paper writes the paper's weights; it takes no --on")
        if not args.dry_run:
            _write_weights(args.db, 1.0, 1.0, 0.0, {"by": "mgdb fit-costs --paper",
                                                    "date": now, "objective": "the paper's costs"},
                           args.wait)
        print(f"{args.db}: matching k1 = 1, k2 = 1, k3 = 0 (the paper)"
              + (" (dry run, not written)" if args.dry_run else ""))
        return 0
    if not args.sources:
        raise CLIError("give the training frames with --on SOURCE... (or --paper)")
    db = load_database(args.db)
    cases = cases_from_args(args)
    bar = tqdm(desc="fit", unit="trial", file=sys.stderr, disable=True if args.quiet else None)

    def progress(done, total, trial):
        bar.total = max(total, done)
        bar.update(1)

    fit = fit_costs(cases, db, objective=args.objective, progress=progress)
    bar.close()
    used = [c for c in cases if c.graph is not None and c.in_view]
    b = fit.best
    exact_before = pooled_accuracy(rank_all(used, db, k=2))
    exact_after = pooled_accuracy(rank_all(used, db, k=2, k1=b.k1, k2=b.k2, k3=b.k3))
    ext = (lambda t: f", extremity error {t.extremity_mm:.1f} mm" if t.extremity_mm is not None else "")
    print(f"{args.db}: {len(db.graphs)} entries; {fit.frames} training frames; objective "
          f"{fit.objective}; {len(fit.trials)} weightings tried")
    for what, t in (("before", fit.before), ("paper", fit.paper), ("after", b)):
        print(f"  {what:<6} k1 = {t.k1:g}, k2 = {t.k2:g}, k3 = {t.k3:g}: part labels "
              f"{_pct(t.accuracy)}{ext(t)}")
    print(f"  with the full matcher: {_pct(exact_before)} before, {_pct(exact_after)} after "
          "(on the training frames: measure held-out frames with `mgdb coverage`)")
    if args.dry_run:
        print("  dry run: mgdb.yaml not written")
        return 0
    prov = {"by": "mgdb fit-costs", "date": now, "objective": fit.objective,
            "sources": [str(s) for s in args.sources], "frames": fit.frames,
            "before": {"k1": fit.before.k1, "k2": fit.before.k2, "k3": fit.before.k3,
                       "label_accuracy": round(exact_before, 5)},
            "after": {"label_accuracy": round(exact_after, 5)}}
    if b.extremity_mm is not None:
        prov["before"]["extremity_mm"] = round(fit.before.extremity_mm, 2)
        prov["after"]["extremity_mm"] = round(b.extremity_mm, 2)
    _write_weights(args.db, b.k1, b.k2, b.k3, prov, args.wait)
    print(f"  written to {args.db}/mgdb.yaml (matching:)")
    return 0

"""The authoring loop measured without a person; writes docs/authoring-loop.md.

A studio grows its MGDB from its own captures: estimate, review the frames the
matcher is least sure of, add them, estimate again. Here the ground truth answers
for the reviewer (every reviewed frame is added with its auto-labels from the true
parts, as ``mgdb generate`` labels entries):

* start database: the library-pose entries of the shipped database (``unit: pose``,
  every body shape it has);
* pool to review: frames of a few ``train/`` trials on a body shape the database
  lacks;
* each round adds ``--step`` frames chosen by ``mgdb queue --select uncertain``'s
  criterion (re-scored against the grown database every round) or at random
  (averaged over ``--seeds``), then measures part-label accuracy and topology on a
  few ``validation/`` frames of the same body shape (measured only, never added).

``python scripts/authoring_loop.py --write docs/authoring-loop.md`` (small by
default: the lead may run it with more frames).
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import replace
from pathlib import Path

# Run as a script: the repository root goes first so the checkout's packages import.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

import numpy as np

from mgdb_tools.candidates import rank_all
from mgdb_tools.cases import iter_bvh_cases
from mgdb_tools.uncertainty import score_graph, select_frames
from volcap.mgdb.database import graph_from_skeleton_graph, load_database

#: The CMU train/ and validation/ trials shipped with the toolkit.
CMU = REPO_ROOT / "synth" / "motion" / "cmu"
POOL = ("02_01", "05_02", "06_02", "13_26")
VALIDATION = ("05_09", "06_13", "12_01", "13_42")


def cases_of(trials, folder: str, frames: str, shape) -> list:
    out = []
    for t in trials:
        for c in iter_bvh_cases(CMU / folder / f"{t}.bvh", frames, height_scale=shape[0],
                                thickness_scale=shape[1]):
            if c.graph is not None and c.in_view:
                out.append(c)
        print(f"  {folder}/{t}: {len(out)} frames so far", file=sys.stderr, flush=True)
    return out


def measure(val, db) -> tuple[float, float]:
    ranked = rank_all(val, db, k=2)
    correct = sum(fc.best.correct for fc in ranked if fc.best)
    total = sum(fc.case.total for fc in ranked)
    topo = np.mean([bool(fc.best and fc.best.topology_ok) for fc in ranked])
    return correct / total, float(topo)


def with_entries(db, cases) -> object:
    graphs = dict(db.graphs)
    for c in cases:
        gid = f"rev-{c.name.replace(':', '-').replace('_', '-')}"
        graphs[gid] = graph_from_skeleton_graph(c.graph, c.gt_labels, id=gid, topology=c.gt_topology,
                                                provenance={"kind": "synthetic", "pose": c.name})
    return replace(db, graphs=graphs)


def run_loop(start, pool, val, criterion: str, rounds: int, step: int, seed: int = 0) -> list:
    db, added, rows = start, [], [(0, *measure(val, start))]
    remaining = list(range(len(pool)))
    order = list(np.random.default_rng(seed).permutation(len(pool)))
    for _ in range(rounds):
        if criterion == "random":
            pick = [i for i in order if i in remaining][:step]
        else:
            scores = [score_graph(i, pool[i].graph, db) for i in remaining]
            graphs = {i: pool[i].graph for i in remaining}
            pick = [s.frame for s in select_frames(scores, step, criterion, graphs=graphs,
                                                   k1=db.k1, k2=db.k2, k3=db.k3)]
        remaining = [i for i in remaining if i not in pick]
        added += [pool[i] for i in pick]
        db = with_entries(start, added)
        rows.append((len(added), *measure(val, db)))
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--db", default=str(REPO_ROOT / "mgdb"), help="database to take the library poses of")
    ap.add_argument("--pool-frames", default="120:-1:150", help="frames of each pool trial")
    ap.add_argument("--val-frames", default="100:-1:240", help="frames of each validation trial")
    ap.add_argument("--shape", default="1.12,0.9", help="height,thickness scale of the performer")
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--step", type=int, default=3)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--write", metavar="MD", default=None)
    args = ap.parse_args(argv)
    t0 = time.time()
    shape = tuple(float(x) for x in args.shape.split(","))
    full = load_database(args.db)
    start = replace(full, graphs={k: m for k, m in full.graphs.items()
                                  if m.provenance.get("unit") == "pose"})
    print(f"start database: {len(start.graphs)} library-pose entries of {args.db}", file=sys.stderr)
    pool = cases_of(POOL, "train", args.pool_frames, shape)
    val = cases_of(VALIDATION, "validation", args.val_frames, shape)
    print(f"pool {len(pool)} frames, validation {len(val)} frames", file=sys.stderr)
    unc = run_loop(start, pool, val, "uncertain", args.rounds, args.step)
    plain = {c: run_loop(start, pool, val, c, args.rounds, args.step) for c in ("margin", "cost")}
    rnd = [run_loop(start, pool, val, "random", args.rounds, args.step, seed=s)
           for s in range(args.seeds)]
    rnd_mean = [(unc[i][0], float(np.mean([r[i][1] for r in rnd])),
                 float(np.mean([r[i][2] for r in rnd]))) for i in range(len(unc))]
    full_acc = measure(val, full)
    minutes = (time.time() - t0) / 60
    md = report(args, start, pool, val, unc, rnd_mean, plain, full, full_acc, minutes)
    print(md)
    if args.write:
        png = Path(args.write).parent / "figures" / "authoring-loop.png"
        plot(unc, rnd_mean, plain, png, len(start.graphs))
        Path(args.write).write_text(md)
    return 0


def report(args, start, pool, val, unc, rnd, plain, full, full_acc, minutes) -> str:
    lines = [
        "# The authoring loop, measured",
        "",
        "*Generated by `python scripts/authoring_loop.py --write docs/authoring-loop.md` "
        f"({minutes:.0f} min on the shared 2-core machine).* The ground truth answers for the "
        "reviewer: each reviewed frame is added to the database with its auto-labels from the "
        "true parts (how `mgdb generate` labels entries).",
        "",
        f"* start database: the {len(start.graphs)} library-pose entries of `{Path(args.db).name}/` "
        "(every body shape it has, no BVH frames, no mixes, no jittered variants);",
        f"* pool to review: {len(pool)} frames (`{args.pool_frames}`) of train/ "
        f"{', '.join(POOL)}, on a body shape the database lacks (height, thickness scale "
        f"{args.shape});",
        f"* measured on {len(val)} frames (`{args.val_frames}`) of validation/ {', '.join(VALIDATION)} "
        "on the same body (measured only, never added);",
        f"* each round reviews {args.step} frames: *uncertain* = `mgdb queue --select uncertain` "
        "(ratio of the best cost to the best other class's, highest first, near-duplicates "
        "skipped; re-scored against the grown database each round), *random* = a random "
        f"sample (mean of {args.seeds} seeds); for comparison the plain criteria *margin* "
        "(lowest runner-up margin first) and *cost* (highest best cost first), with the same "
        "near-duplicate skipping.",
        "",
        "| frames reviewed | part labels: uncertain | random | margin | cost | topology right: uncertain | random | margin | cost |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for i, ((n, ua, ut), (_, ra, rt)) in enumerate(zip(unc, rnd)):
        ma, mt = plain["margin"][i][1:]
        ca, ct = plain["cost"][i][1:]
        lines.append(f"| {n} | {100 * ua:.1f} % | {100 * ra:.1f} % | {100 * ma:.1f} % | "
                     f"{100 * ca:.1f} % | {100 * ut:.0f} % | {100 * rt:.0f} % | {100 * mt:.0f} % | "
                     f"{100 * ct:.0f} % |")
    lines += [
        "",
        f"For scale: the whole shipped database ({len(full.graphs)} entries) gets "
        f"{100 * full_acc[0]:.1f} % part labels and {100 * full_acc[1]:.0f} % topology right on "
        "the same validation frames.",
        "",
        "![accuracy vs frames reviewed](figures/authoring-loop.png)",
        "",
        "Small numbers of frames: read the table as a direction, not a measurement to the "
        "decimal; run with more `--pool-frames`, `--val-frames` and `--rounds` for that.",
        "",
    ]
    return "\n".join(lines)


def plot(unc, rnd, plain, out_png: Path, start_size: int) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=100)
    ax.plot([r[0] for r in unc], [100 * r[1] for r in unc], "o-", color="#d54", label="uncertain")
    ax.plot([r[0] for r in rnd], [100 * r[1] for r in rnd], "s--", color="#27c", label="random (mean)")
    for c, style in (("margin", "^:"), ("cost", "v:")):
        ax.plot([r[0] for r in plain[c]], [100 * r[1] for r in plain[c]], style, color="#888",
                label=f"{c} (plain)", alpha=0.8)
    ax.set_xlabel(f"frames reviewed and added (start: {start_size} library-pose entries)")
    ax.set_ylabel("part-label accuracy on validation (%)")
    ax.legend()
    fig.tight_layout()
    out_png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_png)
    plt.close(fig)


if __name__ == "__main__":
    raise SystemExit(main())

"""How many search nodes exact database queries expand on training frames.

Runs the pipeline's skeleton stages on every frame of a capture rendered from the CMU
``train/`` trials, queries the database exactly (no budget) and prints the distribution
of expanded search nodes and query times, and for candidate budgets the share of
queries that would stop early and whether their best match would change. The
pipeline's ``match_budget`` (volcap.pipeline.PipelineConfig) is chosen from this
output (docs/matching.md). Never run it on validation captures to choose the budget.

``python scripts/measure_match_budget.py CAPTURE [--mgdb DIR]``
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

from volcap.defaults import default_mgdb
from volcap.io.capture import open_capture
from volcap.matching.edit_distance import build_index, match
from volcap.mgdb.database import load_database
from volcap.pipeline import Pipeline, PipelineConfig

BUDGETS = (250, 500, 1_000, 2_000, 5_000, 10_000, 20_000, 50_000)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("capture")
    p.add_argument("--mgdb", default=None)
    a = p.parse_args(argv)
    cap = open_capture(a.capture)
    db = load_database(a.mgdb or default_mgdb())
    index = build_index(db)
    pipe = Pipeline(cap.rig, None, PipelineConfig())
    rows = []
    for frame in cap.frames:
        try:
            g = pipe.skeleton(cap.masks(frame)).graph
        except Exception:
            continue
        st: dict = {}
        t0 = time.perf_counter()
        exact = match(g, index, k=3, stats=st)
        dt = (time.perf_counter() - t0) * 1e3
        same = {}
        for b in BUDGETS:
            got = match(g, index, k=3, max_expanded=b)
            same[b] = bool(got) and got[0].model_id == exact[0].model_id
        rows.append((frame, g.number_of_nodes(), st["expanded"], dt, same))
        print(f"frame {frame}: {g.number_of_nodes()} branches, {st['expanded']} expanded, {dt:.1f} ms",
              file=sys.stderr, flush=True)
    exp = np.array([r[2] for r in rows])
    ms = np.array([r[3] for r in rows])
    print(f"{len(rows)} frames, database of {len(db.graphs)} graphs")
    print(f"expanded: median {np.median(exp):.0f}, p90 {np.percentile(exp, 90):.0f}, "
          f"p99 {np.percentile(exp, 99):.0f}, max {exp.max()}")
    print(f"exact query ms: median {np.median(ms):.1f}, p90 {np.percentile(ms, 90):.1f}, "
          f"p99 {np.percentile(ms, 99):.1f}, max {ms.max():.1f}; "
          f"ms per 1000 expanded: {1000 * ms.sum() / max(1, exp.sum()):.2f}")
    for b in BUDGETS:
        hit = int((exp > b).sum())
        changed = sum(not r[4][b] for r in rows)
        print(f"budget {b:>6}: stops {hit} queries ({hit / len(rows):.0%}), best match changes in {changed}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Database queries of real motion: the shipped MGDB against validation frames.

The synthetic graphs of ``bench_matching`` are easy to match; graphs of real motion
(limbs touching, extra branches, topologies the database lacks) are what a user's
query costs. This renders every ``every``-th frame of the CMU validation trials
(``synth/motion/cmu/validation``, default body), carves and thins them with the
pipeline's defaults, and times :func:`volcap.matching.edit_distance.match` (k = 3, the
pipeline's search budget) against the shipped database, on one core, after warm-up.

Run as a script: ``python scripts/bench_queries.py [--mgdb DIR] [--every N]``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

# Run as a script, not installed: the repository root goes first on sys.path so that
# volcap and synth import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

from synth.body import load_body
from synth.frames import iter_bvh_frames
from synth.render import Renderer
from synth.skinning import pose_body
from volcap.defaults import default_mgdb
from volcap.hull.cameras import studio8
from volcap.matching.edit_distance import build_index, match
from volcap.mgdb.database import load_database
from volcap.pipeline import Pipeline, PipelineConfig

from accuracy import VALIDATION_DIR  # the same trials the accuracy report measures


def validation_graphs(every: int = 240, start: int = 30) -> list[tuple[str, object]]:
    """``(name, skeleton graph)`` of every ``every``-th frame of each validation trial."""
    rig, body = studio8(), load_body()
    pipe = Pipeline(rig, None, PipelineConfig())
    out = []
    with Renderer(rig) as r:
        for path in sorted(VALIDATION_DIR.glob("*.bvh")):
            for item in iter_bvh_frames(path, f"{start}::{every}", body=body):
                posed = pose_body(body, item.rotations, root_translation=item.root_translation,
                                  root_rotation=item.root_rotation)
                masks = r.masks(posed.vertices, posed.faces)
                try:
                    res = pipe.skeleton(masks)
                except Exception:  # out of the field of view: nothing to query
                    continue
                out.append((item.name, res.graph))
    return out


def bench_queries(mgdb=None, every: int = 240, repeats: int = 3) -> dict:
    """Median, 99th percentile and worst query time (ms), and how often the budget stops it."""
    db_path = Path(mgdb) if mgdb else default_mgdb()
    db = load_database(db_path)
    index = build_index(db)
    budget = PipelineConfig().match_budget
    graphs = validation_graphs(every)
    for _, g in graphs[:3]:  # warm-up: numba kernels
        match(g, index, k=3, max_expanded=budget)
    old = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    if old:
        os.sched_setaffinity(0, {min(old)})
    times, inexact, expanded = [], 0, []
    try:
        for _, g in graphs:
            best = float("inf")
            for _ in range(repeats):
                stats: dict = {}
                t0 = time.perf_counter()
                match(g, index, k=3, stats=stats, max_expanded=budget)
                best = min(best, (time.perf_counter() - t0) * 1e3)
            times.append(best)
            inexact += not stats["exact"]
            expanded.append(stats["expanded"])
    finally:
        if old:
            os.sched_setaffinity(0, old)
    return {"mgdb": str(db_path), "mgdb_graphs": len(db.graphs), "frames": len(graphs),
            "every": every, "budget": budget,
            "query_median_ms": float(statistics.median(times)) if times else None,
            "query_p99_ms": float(np.percentile(times, 99)) if times else None,
            "query_max_ms": float(max(times)) if times else None,
            "budget_hit": inexact, "expanded_median": float(statistics.median(expanded)) if expanded else None}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--mgdb", default=None, help="database (default: the shipped mgdb/)")
    p.add_argument("--every", type=int, default=240, help="every N-th frame of each trial")
    a = p.parse_args(argv)
    print(json.dumps(bench_queries(a.mgdb, a.every), indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

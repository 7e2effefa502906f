"""Scaling: time per frame against voxel pitch and against database size.

Section ``scaling`` of ``scripts/bench.py``: the end-to-end pipeline (masks in memory,
the paper's polyline joints, one core) on the 8 library poses of the end-to-end
benchmark,

* at 2, 1.5 and 1 cm with the shipped database (built at 2 cm: at finer pitches the
  matches may be worse; only time is measured here), and
* at 2 cm against databases of 23 and 1,000 graphs (evenly spaced subsets of the
  shipped one, by id), the shipped one, and ten times the shipped one (each graph
  plus nine copies under new ids whose node lengths and volumes are scaled by
  independent factors in [0.95, 1.05], so that the copies are not exact duplicates;
  the trick of ``scripts/coldstart.py --scale``, in memory).

Writes a log-log PNG (``docs/figures/scaling.png``) of the medians.
"""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

import numpy as np

from volcap.mgdb.database import Database, ModelGraph, load_database
from volcap.pipeline import Pipeline, PipelineConfig

__all__ = ["subset_database", "scaled_database", "time_frames", "bench_scaling",
           "scaling_markdown", "scaling_png"]

PITCHES_M = (0.02, 0.015, 0.01)
#: Relative jitter of the node attributes of the copies in a scaled database.
COPY_JITTER = 0.05


def subset_database(db: Database, n: int) -> Database:
    """``n`` graphs of ``db`` evenly spaced in id order (all of them when ``n >= len(db)``)."""
    ids = sorted(db.graphs)
    if n < len(ids):
        ids = [ids[i] for i in np.unique(np.linspace(0, len(ids) - 1, n).round().astype(int))]
    return Database(path=db.path, name=f"{db.name}[{len(ids)}]", description=db.description,
                    k1=db.k1, k2=db.k2, graphs={i: db.graphs[i] for i in ids},
                    labels=db.labels, k3=db.k3)


def scaled_database(db: Database, copies: int, seed: int = 0) -> Database:
    """``db`` plus ``copies`` jittered copies of every graph under new ids."""
    rng = np.random.default_rng(seed)
    graphs = {}
    for gid in sorted(db.graphs):
        m = db.graphs[gid]
        graphs[gid] = m
        for k in range(1, copies + 1):
            g = m.graph.copy()
            for _, d in g.nodes(data=True):
                for key in ("length", "volume"):
                    d[key] = float(d[key]) * float(rng.uniform(1 - COPY_JITTER, 1 + COPY_JITTER))
            graphs[f"c{k}-{gid}"] = ModelGraph(f"c{k}-{gid}", m.topology, m.provenance, g)
    return Database(path=db.path, name=f"{db.name}x{copies + 1}", description=db.description,
                    k1=db.k1, k2=db.k2, graphs=graphs, labels=db.labels, k3=db.k3)


def time_frames(pipe: Pipeline, frames, repeats: int) -> dict:
    """Median ms per frame (wall and CPU; per stage: wall) of ``pipe.run``, after a warm-up."""
    for _, masks in frames:
        pipe.run(masks)
    totals, cpus, stages, voxels = [], [], {}, []
    for _ in range(repeats):
        for _, masks in frames:
            t0, c0 = time.perf_counter(), time.process_time()
            fr = pipe.run(masks)
            totals.append((time.perf_counter() - t0) * 1e3)
            cpus.append((time.process_time() - c0) * 1e3)
            voxels.append(fr.fields.get("n_voxels", 0))
            for k, v in fr.timings_ms.items():
                stages.setdefault(k, []).append(v)
    return {"total_ms": float(statistics.median(totals)),
            "total_cpu_ms": float(statistics.median(cpus)),
            "match_ms": float(statistics.median(stages.get("match", [0.0]))),
            "stage_median_ms": {k: float(statistics.median(v)) for k, v in stages.items()},
            "voxels_median": int(statistics.median(voxels))}


def bench_scaling(rig, frames, mgdb, repeats: int = 2, sizes=(23, 1000), copies: int = 9) -> dict:
    """Time per frame vs pitch and vs database size (one core, see the module docstring)."""
    shipped = load_database(mgdb)
    old = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    out: dict = {"frames": len(frames), "repeats": repeats, "pitch": [], "db": []}
    try:
        for pitch in PITCHES_M:
            t0 = time.perf_counter()
            pipe = Pipeline(rig, shipped, PipelineConfig(pitch=pitch, joint_mode="polyline"))
            setup_s = time.perf_counter() - t0
            if old:
                os.sched_setaffinity(0, {min(old)})
            out["pitch"].append({"pitch_m": pitch, "graphs": len(shipped.graphs),
                                 "setup_s": setup_s, **time_frames(pipe, frames, repeats)})
            if old:
                os.sched_setaffinity(0, old)
        dbs = [subset_database(shipped, n) for n in sizes if n < len(shipped.graphs)]
        dbs += [shipped, scaled_database(shipped, copies)]
        for db in dbs:
            pipe = Pipeline(rig, db, PipelineConfig(joint_mode="polyline"))
            if old:
                os.sched_setaffinity(0, {min(old)})
            out["db"].append({"graphs": len(db.graphs), **time_frames(pipe, frames, repeats)})
            if old:
                os.sched_setaffinity(0, old)
    finally:
        if old:
            os.sched_setaffinity(0, old)
    return out


def scaling_png(r: dict, out_png: Path) -> Path:
    """Log-log plot: ms per frame vs voxel count (pitch) and vs database size."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = r["scaling"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
    vox = [p["voxels_median"] for p in s["pitch"]]
    a.loglog(vox, [p["total_cpu_ms"] for p in s["pitch"]], "o-", label="end to end (CPU)")
    a.loglog(vox, [p["stage_median_ms"].get("carve", np.nan) for p in s["pitch"]], "s--", label="carve")
    a.loglog(vox, [p["stage_median_ms"].get("thinning", np.nan) for p in s["pitch"]], "^--",
             label="thinning")
    for p, v in zip(s["pitch"], vox):
        a.annotate(f"{100 * p['pitch_m']:g} cm", (v, p["total_cpu_ms"]), textcoords="offset points",
                   xytext=(4, 4), fontsize=8)
    a.set_xlabel("voxels in the hull (median)")
    a.set_ylabel("ms per frame (median)")
    a.set_title("voxel pitch (shipped MGDB)")
    a.legend(fontsize=8)
    n = [d["graphs"] for d in s["db"]]
    b.loglog(n, [d["total_cpu_ms"] for d in s["db"]], "o-", label="end to end (CPU)")
    b.loglog(n, [d["match_ms"] for d in s["db"]], "s--", label="match")
    b.set_xlabel("graphs in the MGDB")
    b.set_title("database size (2 cm)")
    b.legend(fontsize=8)
    for ax in (a, b):
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    out_png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out_png, dpi=110)
    plt.close(fig)
    return out_png


def scaling_markdown(r: dict, png: str | None = None) -> list[str]:
    """The scaling section of docs/performance.md (two tables and the figure)."""
    s = r.get("scaling")
    if not s:
        return []
    out = ["", "## Scaling", "",
           f"Time per frame, end to end on one core from masks in memory (median of {s['frames']} "
           f"library frames x {s['repeats']}), against the voxel pitch (shipped MGDB) and against "
           "the database size (2 cm; subsets of the shipped MGDB, and the shipped one with nine "
           "jittered copies of every graph, `scripts/bench_scaling.py`). Stages are wall time; "
           "the total is given as CPU time too, the steadier figure on a shared machine (the "
           "process is pinned to one core, so its compiled kernels' threads share that core):", "",
           "| pitch (cm) | voxels (median) | carve (ms) | thinning (ms) | match (ms) | total (ms) "
           "| total, CPU (ms) | set-up (s) |",
           "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for p in s["pitch"]:
        st = p["stage_median_ms"]
        out.append(f"| {100 * p['pitch_m']:g} | {p['voxels_median']:,} | {st.get('carve', 0):.2f} | "
                   f"{st.get('thinning', 0):.2f} | {p['match_ms']:.2f} | {p['total_ms']:.2f} | "
                   f"{p['total_cpu_ms']:.2f} | {p['setup_s']:.1f} |")
    out += ["", "| graphs | match (ms) | total (ms) | total, CPU (ms) |", "| ---: | ---: | ---: | ---: |"]
    for d in s["db"]:
        out.append(f"| {d['graphs']:,} | {d['match_ms']:.2f} | {d['total_ms']:.2f} | "
                   f"{d['total_cpu_ms']:.2f} |")
    if png:
        out += ["", f"![time per frame vs pitch and database size]({png})"]
    return out

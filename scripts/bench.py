"""All stage benchmarks, side by side with their peers, in one process.

``python scripts/bench.py --write docs/performance.md`` (``make bench``). Every
ratio compares two implementations on the same input in the same process, so
machine noise affects both alike; no test asserts wall-clock limits. Numba
kernels are compiled (warmed up) before anything is timed.

Inputs are the issue's: 8 silhouettes of 1024x768 from the ``studio8`` rig of the
MakeHuman body rendered through OSMesa, 2 cm voxels, a person-sized volume.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

# Run as a script (python scripts/bench.py), not installed: the repository root
# goes first on sys.path so that volcap, synth and tests.fixtures (the benchmark shapes)
# import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

import numpy as np

from bench_floors import FLOORS
from bench_parallel import decode_rows, parallel_markdown
from bench_scaling import scaling_markdown, scaling_png
from bench_timing import median_ms

#: The scaling figure, relative to docs/ (written with the report).
SCALING_PNG = "figures/scaling.png"


SECTIONS = ("carving", "thinning", "matching", "queries", "synth", "end_to_end", "end_to_end_body",
            "decode", "parallel", "scaling")

# Paper, section 3.2 (one frame, 2006 hardware): reconstruction 5.75 s, thinning 0.62 s,
# skeleton analysis and graph 0.097 s, matching 0.059 s, labels and joints 0.006 s.
PAPER_S = {"carve": 5.75, "thinning": 0.62, "graph": 0.097, "match": 0.059, "joints": 0.006,
           "frame": 6.5}



def _person_frames(poses=("t_pose", "walk_l", "hands_clasped", "arms_on_body", "legs_together",
                          "knee_raised_l", "hands_on_hips", "squat")):
    """8 in-memory masks per library pose, rendered once."""
    from synth.body import load_body
    from synth.poses import load_library
    from synth.render import Renderer
    from synth.skinning import pose_body
    from volcap.hull.cameras import studio8

    rig, body, lib = studio8(), load_body(), load_library()
    with Renderer(rig) as r:
        frames = []
        for name in poses:
            posed = pose_body(body, lib[name].rotations)
            frames.append((name, r.masks(posed.vertices, posed.faces)))
    return rig, frames


def bench_end_to_end(repeats: int = 3, mgdb=None, joint_mode: str = "polyline") -> dict:
    """Frames per second of the whole pipeline on one core, masks already in memory.

    The process is pinned to one core (``sched_setaffinity``) for the timed part;
    image decoding (PNG -> masks) is measured separately on the same frames.
    ``joint_mode="body"`` fits the articulated body per frame (untracked: every
    frame fits all its start poses, the costlier case); its stage time is ``body``.
    """
    import tempfile

    from volcap.io.capture import CaptureWriter, open_capture
    from volcap.defaults import default_mgdb
    from volcap.mgdb.database import load_database
    from volcap.pipeline import Pipeline, PipelineConfig

    rig, frames = _person_frames()
    db_path = Path(mgdb) if mgdb else default_mgdb()
    db = load_database(db_path)
    pipe = Pipeline(rig, db, PipelineConfig(joint_mode=joint_mode))
    for _, masks in frames:  # warm-up: numba kernels, carving tables
        pipe.run(masks)
    old = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    if old:
        os.sched_setaffinity(0, {min(old)})
    try:
        totals, stages = [], {}
        for _ in range(repeats):
            for _, masks in frames:
                t0 = time.perf_counter()
                fr = pipe.run(masks)
                totals.append((time.perf_counter() - t0) * 1e3)
                for k, v in fr.timings_ms.items():
                    stages.setdefault(k, []).append(v)
                if fr.error is not None:
                    raise RuntimeError(fr.error)
    finally:
        if old:
            os.sched_setaffinity(0, old)
    with tempfile.TemporaryDirectory() as tmp:
        with CaptureWriter(tmp, rig) as w:
            for i, (_, masks) in enumerate(frames):
                w.write_masks(i, masks)
        cap = open_capture(tmp)
        decode = [median_ms(lambda i=i: cap.masks(i), 1) for i in range(len(frames))]
    med = float(statistics.median(totals))
    return {"frames": len(frames) * repeats, "mgdb": str(db_path), "mgdb_graphs": len(db.graphs),
            "total_median_ms": med, "total_p95_ms": float(np.percentile(totals, 95)),
            "fps_one_core": 1000.0 / med,
            "stage_median_ms": {k: float(statistics.median(v)) for k, v in stages.items()},
            "decode_8_masks_median_ms": float(statistics.median(decode))}


def collect(repeats: int = 15, only=None) -> dict:
    """Run the benchmark sections; returns a JSON-able report."""
    from bench_carving import bench_carving
    from bench_matching import bench_matching
    from bench_synth import bench_synth
    from bench_thinning import bench_thinning

    only = set(only or SECTIONS)
    report: dict = {"machine": machine_info(), "repeats": repeats}
    if "carving" in only:
        report["carving"] = bench_carving(repeats=repeats)
    if "thinning" in only:
        from volcap.hull.carving import Carver
        from volcap.skeleton.morphology import cleanup
        rig, frames = _person_frames(poses=("t_pose",))
        person = cleanup(Carver(rig).carve(frames[0][1]))
        report["thinning"] = bench_thinning(person, repeats=max(5, repeats))
        report["thinning"]["input"] = "MakeHuman t_pose, 8 OSMesa views, 2 cm, cleaned"
    if "matching" in only:
        report["matching"] = bench_matching()
    if "queries" in only:
        from bench_queries import bench_queries
        report["queries"] = bench_queries()
    if "synth" in only:
        report["synth"] = bench_synth(repeats=max(3, repeats // 3))
    if "end_to_end" in only:
        report["end_to_end"] = bench_end_to_end(repeats=max(3, repeats // 3))
    if "end_to_end_body" in only:
        report["end_to_end_body"] = bench_end_to_end(repeats=max(3, repeats // 3), joint_mode="body")
    report.update(from_disk_and_scaling(only, repeats))
    return report


def from_disk_and_scaling(only, repeats: int, mgdb=None) -> dict:
    """Sections decode, parallel (``--jobs``) and scaling (scripts/bench_parallel.py, bench_scaling.py)."""
    from bench_parallel import bench_decode, bench_jobs
    from bench_scaling import bench_scaling
    from volcap.defaults import default_mgdb

    out: dict = {}
    if not {"decode", "parallel", "scaling"} & set(only):
        return out
    rig, frames = _person_frames()
    db = Path(mgdb) if mgdb else default_mgdb()
    if "decode" in only:
        out["decode"] = bench_decode(rig, frames, repeats=max(5, repeats))
    if "parallel" in only:
        out["parallel"] = bench_jobs(rig, frames, db)
    if "scaling" in only:
        out["scaling"] = bench_scaling(rig, frames, db)
    return out


def machine_info() -> dict:
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import numba
    import open3d
    import skimage
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "numpy": np.__version__, "numba": numba.__version__, "open3d": open3d.__version__,
            "scikit-image": skimage.__version__, "system": platform.platform(),
            "date": time.strftime("%Y-%m-%d")}


def _floor(ours_ms=None, ratio=None, *, ms=None, x=None, fps=None, rate=None, note=""):
    """``(text, met)`` of a floor: ``ours_ms <= ms``, ``ratio >= x``, ``fps`` frames/s or more.

    The frame rate checked is ``rate`` (frames per second) when given, else ``1000 / ours_ms``.

    ``met`` is None when the row has no floor, False when a value it needs is missing.
    """
    parts, ok = [], []
    if ms is not None:
        parts.append(f"<= {ms:g} ms")
        ok.append(ours_ms is not None and ours_ms <= ms)
    if x is not None:
        parts.append(f">= {x:g}x")
        ok.append(ratio is not None and ratio >= x)
    if fps is not None:
        parts.append(f">= {fps:g} fps")
        if rate is None and ours_ms:
            rate = 1e3 / ours_ms
        ok.append(rate is not None and rate >= fps)
    return ", ".join(parts) + note, (all(ok) if ok else None)


def _rows(r: dict) -> list[tuple]:
    """(stage, paper, peer name, peer ms, ours ms, ratio, floor text, floor met) rows."""
    F = FLOORS
    rows = []

    def row(stage, paper, peer, peer_ms, ours, ratio, **floor):
        rows.append((stage, paper, peer, peer_ms, ours, ratio, *_floor(ours, ratio, **floor)))

    c, t, m, s, e = (r.get(k) for k in ("carving", "thinning", "matching", "synth", "end_to_end"))
    if c:
        row("carving, 8x1024x768 -> 2 cm", PAPER_S["carve"] * 1e3, "open3d carve_silhouette",
            c["open3d_ms"], c["ours_common_ms"], c["speedup_vs_open3d"],
            ms=F["carve_ms"], x=F["carve_vs_open3d"])
        if "noisy_ms" in c:
            row("carving, noisy masks (synth default noise)", None, "open3d carve_silhouette",
                c["noisy_open3d_ms"], c["noisy_ms"], c["noisy_speedup_vs_open3d"],
                ms=F["carve_ms"], x=F["carve_vs_open3d"])
        row("cleanup (closing/opening)", None, "", None, c["cleanup_ms"], None, ms=F["cleanup_ms"])
    if t:
        row("distance + thinning (cropped box)", PAPER_S["thinning"] * 1e3,
            "skimage skeletonize, same box", t["skimage_cropped_ms"], t["ours_cropped_ms"],
            t["speedup_cropped"], ms=F["thin_ms"], x=F["thin_vs_skimage"])
        row("distance + thinning (full array)", None, "skimage skeletonize, full array",
            t["skimage_full_ms"], t["ours_ms"], t["speedup_full"])
        row("skeleton graph", PAPER_S["graph"] * 1e3, "skan Skeleton+summarize",
            t["skan_ms"], t["graph_ms"], t["graph_vs_skan"], ms=F["graph_ms"], x=F["graph_vs_skan"])
    if m:
        row("exact GED, one pair (6-9 nodes)", None, "networkx graph_edit_distance",
            m["median_networkx_s"] * 1e3, m["median_ours_s"] * 1e3,
            m["median_speedup_vs_networkx"], x=F["ged_vs_networkx"])
        row("DB query, 23 graphs", PAPER_S["match"] * 1e3, "", None,
            m["db23_query_median_s"] * 1e3, None, ms=F["db23_ms"])
        row("DB query, 1,000 graphs", None, "", None, m["db1000_query_median_s"] * 1e3,
            None, ms=F["db1000_ms"])
    q = r.get("queries")
    if q:
        row(f"DB query, shipped ({q['mgdb_graphs']:,} graphs), {q['frames']} validation "
            f"frames, median", None, "", None, q["query_median_ms"], None, ms=F["shipped_query_ms"])
        row("  same, 99th percentile", None, "", None, q["query_p99_ms"], None,
            ms=F["shipped_query_p99_ms"], note=f"; budget hit in {q['budget_hit']}")
    if e:
        st = e["stage_median_ms"]
        row("labels + joints", PAPER_S["joints"] * 1e3, "", None,
            st.get("labels", 0) + st.get("joints", 0), None, ms=F["labels_joints_ms"])
        row("end to end, one core, masks in memory", PAPER_S["frame"] * 1e3, "", None,
            e["total_median_ms"], None, fps=F["fps"], rate=e.get("fps_one_core"))
        row("decoding 8 mask PNGs (reported apart)", None, "", None,
            e["decode_8_masks_median_ms"], None)
    b = r.get("end_to_end_body")
    if b:
        row("body fit, all start poses (--joints body)", None, "", None,
            b["stage_median_ms"].get("body", 0.0), None, ms=F["body_fit_ms"], note=", one core")
        row("end to end, one core, --joints body", None, "", None, b["total_median_ms"],
            None, fps=F["fps_body"], rate=b.get("fps_one_core"))
    if s:
        row("synth frame: pose, 8 masks, ground truth", None, "", None, s["full_frame_ms"],
            None, ms=F["synth_frame_ms"], note=", one core")
    for stage, paper, peer, peer_ms, ours, ratio in decode_rows(r):
        row(stage, paper, peer, peer_ms, ours, ratio, ms=F["decode_ms"])
    return rows


def _met(met) -> str:
    return "" if met is None else ("yes" if met else "**no**")


def _fmt(v, nd=2):
    return "" if v is None else f"{v:.{nd}f}"


def text_table(r: dict) -> str:
    lines = [f"{'stage':42s} {'paper ms':>9s} {'peer ms':>9s} {'ours ms':>9s} {'ratio':>7s}  floor"]
    for stage, paper, peer, peer_ms, ours, ratio, floor, met in _rows(r):
        lines.append(f"{stage:42s} {_fmt(paper, 0):>9s} {_fmt(peer_ms):>9s} {_fmt(ours):>9s} "
                     f"{_fmt(ratio, 1):>7s}  {floor}"
                     + ("" if met is None else (" met" if met else " NOT MET"))
                     + (f"   (peer: {peer})" if peer else ""))
    if "end_to_end" in r:
        lines.append(f"end-to-end frames per second (one core): {r['end_to_end']['fps_one_core']:.1f}")
    if "end_to_end_body" in r:
        lines.append("end-to-end frames per second, --joints body (one core): "
                     f"{r['end_to_end_body']['fps_one_core']:.1f}")
    return "\n".join(lines)


def markdown_report(r: dict) -> str:
    m = r["machine"]
    out = ["# Performance", "",
           "Generated by `make bench` (`python scripts/bench.py --write docs/performance.md`); "
           "do not edit by hand. Medians over repeated runs after warm-up; peers run side by side "
           "in the same process on the same inputs (the floors and whether each is met in the last two "
           "columns). The paper's "
           "times are its section 3.2 figures on 2006 hardware.", "",
           f"Machine: {m['cpu']}, {m['cores']} cores; Python {m['python']}, NumPy {m['numpy']}, "
           f"numba {m['numba']}, open3d {m['open3d']}, scikit-image {m['scikit-image']}; "
           f"{m['system']}; {m['date']}.", "",
           "| stage | paper (ms) | peer | peer (ms) | ours (ms) | speed-up vs peer | floor | met |",
           "| --- | ---: | --- | ---: | ---: | ---: | --- | --- |"]
    for stage, paper, peer, peer_ms, ours, ratio, floor, met in _rows(r):
        out.append(f"| {stage} | {_fmt(paper, 0)} | {peer} | {_fmt(peer_ms)} | {_fmt(ours)} | "
                   f"{_fmt(ratio, 1) + 'x' if ratio else ''} | {floor} | {_met(met)} |")
    if "end_to_end" in r:
        e = r["end_to_end"]
        out += ["", f"End to end: **{e['fps_one_core']:.1f} frames per second on one core** "
                f"(median {e['total_median_ms']:.1f} ms, p95 {e['total_p95_ms']:.1f} ms per frame, "
                f"{e['frames']} frames of 8 library poses, MGDB of {e['mgdb_graphs']} graphs), from 8 masks "
                f"in memory at 2 cm; decoding the 8 mask PNGs adds {e['decode_8_masks_median_ms']:.1f} ms. "
                "The paper: 6.5 s per frame.", "", "Per-stage medians (ms):", "",
                "| " + " | ".join(e["stage_median_ms"]) + " |",
                "|" + " ---: |" * len(e["stage_median_ms"]),
                "| " + " | ".join(f"{v:.2f}" for v in e["stage_median_ms"].values()) + " |"]
    if "end_to_end_body" in r:
        b = r["end_to_end_body"]
        ok = b["fps_one_core"] >= FLOORS["fps_body"]
        out += ["", f"End to end with the body fit (`--joints body`, untracked): "
                f"**{b['fps_one_core']:.1f} frames per second on one core** (median "
                f"{b['total_median_ms']:.1f} ms, of which the body fit "
                f"{b['stage_median_ms'].get('body', 0.0):.1f} ms; same frames and database); floor "
                f"{FLOORS['fps_body']:g} fps {'met' if ok else 'not met'}."]
    if "synth" in r:
        s = r["synth"]
        keys = [k for k in s if k.endswith("_ms") and not k.startswith("floor")]
        out += ["", "Synthetic data (`synth`, OSMesa, 1024x768, median ms):", "",
                "| " + " | ".join(k[:-3] for k in keys) + " |", "|" + " ---: |" * len(keys),
                "| " + " | ".join(f"{s[k]:.1f}" for k in keys) + " |"]
    c = r.get("carving") or {}
    if "noisy_ms" in c:
        out += ["", f"Carving noisy masks (the stick figure's silhouettes with synth's default "
                f"segmentation noise, common volume): {c['noisy_ms']:.2f} ms with the hit masks "
                f"({c['noisy_blocks_alive']:,} blocks of 8 alive, "
                f"{c['noisy_footprint_blocks_alive']:,} to the footprints alone), "
                f"{c['noisy_footprints_only_ms']:.2f} ms with the footprints only "
                f"(`Carver(hits_after=10**9)`); same hull: "
                f"{'yes' if c['noisy_same_hull_as_footprints_only'] else 'NO'}."]
    if "matching" in r:
        mm = r["matching"]
        out += ["", f"Matching: models never fully searched in the 1,000-graph query: "
                f"{100 * mm['db1000_never_searched_fraction']:.0f} %; worst 1,000-graph query "
                f"{mm['db1000_query_max_s'] * 1e3:.1f} ms; an input with {mm['whiskers_nodes']} branches "
                f"(whiskers) against a body model: {mm['whiskers_ged_s'] * 1e3:.2f} ms."]
    out += parallel_markdown(r)
    out += accuracy_section(ACCURACY_JSON)
    out += ["", "Raw numbers: `python scripts/bench.py --json FILE`."]
    out += scaling_markdown(r, SCALING_PNG if "scaling" in r else None) + [""]
    return "\n".join(out)


#: Written by ``python scripts/accuracy.py --write docs/accuracy.md``.
ACCURACY_JSON = Path(__file__).resolve().parent.parent / "docs" / "accuracy.json"


def accuracy_section(path: Path) -> list[str]:
    """The issue's accuracy floors, as last measured by ``scripts/accuracy.py``."""
    if not path.is_file():
        return []
    from accuracy import FLOOR_SETS

    sets = json.loads(path.read_text())

    def cell(s, key, fmt, ok):
        v = s.get(key)
        return "n/a" if v is None else fmt.format(v) + ("" if ok(v) else " (not met)")

    out = ["", "Accuracy floors, as last measured by `python scripts/accuracy.py` "
           "(docs/accuracy.md; held-out data, not re-measured by `make bench`). Sets not "
           "marked floor are checks:", "",
           "| set | floor? | topology correct (>= 90 %, library) | part labels (>= 90 %) | "
           "extremity error, mean (<= 50 mm) | frames per second (>= 30) |",
           "| --- | --- | ---: | ---: | ---: | ---: |"]
    for name, s in sets.items():
        if not isinstance(s, dict) or name.startswith("val_"):
            continue  # the producing commit; validation trials are in docs/accuracy.md
        if name.startswith("library"):
            topo = cell(s, "topology_rate", "{:.1%}", lambda v: v >= 0.9)
        else:  # the issue floors topology on the library frames only
            topo = cell(s, "topology_rate", "{:.1%}", lambda v: True) + " (reported)"
        out.append(f"| `{name}` | {'floor' if name in FLOOR_SETS else 'check'} | {topo} | "
                   f"{cell(s, 'label_accuracy', '{:.1%}', lambda v: v >= 0.9)} | "
                   f"{cell(s, 'extremity_mean_mm', '{:.1f}', lambda v: v <= 50)} | "
                   f"{cell(s, 'fps_median', '{:.2f}', lambda v: v >= 30)} |")
    return out


#: Heading of the section of docs/performance.md that scripts/coldstart.py writes.
COLD_START_HEADING = "## Cold start"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=15)
    p.add_argument("--only", default=None, help="comma-separated subset of " + ",".join(SECTIONS))
    p.add_argument("--json", metavar="FILE", default=None, help="also write the raw report")
    p.add_argument("--write", metavar="MD", default=None, help="write the Markdown report")
    a = p.parse_args(argv)
    report = collect(a.repeats, a.only.split(",") if a.only else None)
    print(text_table(report))
    if a.json:
        Path(a.json).write_text(json.dumps(report, indent=1))
    if a.write:
        from volcap.io.atomic import atomic_write_text
        # The "Cold start" section is written by scripts/coldstart.py; keep it.
        old = Path(a.write).read_text(encoding="utf-8") if Path(a.write).is_file() else ""
        kept = old[old.index(COLD_START_HEADING):] if COLD_START_HEADING in old else ""
        body = markdown_report(report)
        if "scaling" in report:
            scaling_png(report, Path(a.write).parent / SCALING_PNG)
        atomic_write_text(a.write, body.rstrip("\n") + "\n\n" + kept if kept else body)
        print(f"wrote {a.write}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""From disk: mask decoding (ours vs PIL) and ``volcap estimate --jobs N`` throughput.

Sections ``decode`` and ``parallel`` of ``scripts/bench.py``. Both take the 8 library
poses of the end-to-end benchmark (8 OSMesa masks of 1024x768 each), written to a
temporary capture.

* decode: the 8 mask PNGs of a frame read by PIL (``volcap.hull.silhouettes.read_mask``)
  and by the capture reader (``volcap.io.maskpng.read_mask_fast``) side by side in this
  process; the arrays are checked equal.
* parallel: the capture (the 8 poses repeated) estimated with ``jobs=1`` and
  ``jobs=2`` through ``volcap.estimate.estimate_capture``; the results are checked
  equal apart from ``timings_ms``. Reported: wall time of the whole call (start-up
  of the workers and their database load included), the steady rate (frames per
  second from the 2N-th frame finished to the last, N = jobs) and CPU time (this
  process and its workers). On a shared machine the wall-clock ratio depends on
  the other load, which is reported (load average).
"""

from __future__ import annotations

import os
import resource
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from volcap.estimate import estimate_capture
from volcap.hull.silhouettes import read_mask
from volcap.io.capture import CaptureWriter, open_capture
from volcap.io.maskpng import FAST_DECODER, read_mask_fast
from volcap.mgdb.database import load_database
from volcap.pipeline import PipelineConfig

__all__ = ["bench_decode", "bench_jobs", "write_capture", "decode_rows", "parallel_markdown"]


#: The paper's polyline joints, as the parallel throughput was first measured.
_CONFIG = PipelineConfig(joint_mode="polyline")


def write_capture(root: Path, rig, frames, copies: int = 1) -> Path:
    """A capture of ``frames`` (name, 8 masks) repeated ``copies`` times."""
    with CaptureWriter(root, rig) as w:
        i = 0
        for _ in range(copies):
            for _, masks in frames:
                w.write_masks(i, masks)
                i += 1
    return root


def _median_ms(fn, repeats: int, clock=time.perf_counter) -> float:
    fn()
    ts = []
    for _ in range(repeats):
        t0 = clock()
        fn()
        ts.append((clock() - t0) * 1e3)
    return float(statistics.median(ts))


def bench_decode(rig, frames, repeats: int = 10) -> dict:
    """Median ms to read the 8 mask PNGs of a frame: PIL vs ours, wall and CPU time."""
    with tempfile.TemporaryDirectory() as tmp:
        cap = write_capture(Path(tmp) / "cap", rig, frames)
        paths = [sorted((cap / "frames" / f"{i:06d}").glob("*.mask.png")) for i in range(len(frames))]
        for ps in paths:
            for p in ps:
                if not np.array_equal(read_mask(p), read_mask_fast(p)):
                    raise RuntimeError(f"{p}: the fast reader differs from PIL")
        out = {"decoder": FAST_DECODER, "frames": len(frames)}
        for clock, tag in ((time.perf_counter, ""), (time.process_time, "_cpu")):
            pil = [_median_ms(lambda ps=ps: [read_mask(p) for p in ps], repeats, clock) for ps in paths]
            ours = [_median_ms(lambda ps=ps: [read_mask_fast(p) for p in ps], repeats, clock)
                    for ps in paths]
            out[f"pil{tag}_ms"] = float(statistics.median(pil))
            out[f"ours{tag}_ms"] = float(statistics.median(ours))
        out["speedup"] = out["pil_ms"] / out["ours_ms"]
        out["speedup_cpu"] = out["pil_cpu_ms"] / out["ours_cpu_ms"]
        return out


def _children_cpu_s() -> float:
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def _strip(doc: dict) -> list:
    return [{k: v for k, v in f.items() if k != "timings_ms"} for f in doc["frames"]]


def bench_jobs(rig, frames, mgdb, jobs=(1, 2), copies: int = 12) -> dict:
    """Throughput of :func:`estimate_capture` with each number of worker processes."""
    db = load_database(mgdb)
    with tempfile.TemporaryDirectory() as tmp:
        cap = open_capture(write_capture(Path(tmp) / "cap", rig, frames, copies))
        estimate_capture(cap, db, _CONFIG, frames=cap.frames[:len(frames)])  # warm-up
        runs, docs = {}, {}
        load_before = os.getloadavg()
        for n in jobs:
            # a short run (2N frames) first: its CPU time is the start-up plus 2N frames,
            # so the long run's extra CPU over it is what the frames cost (machine load
            # does not change CPU time the way it changes wall time)
            short_cpu = _run(cap, db, n, cap.frames[:2 * n])[1]["cpu_s"]
            docs[n], runs[n] = _run(cap, db, n, cap.frames)
            extra = len(cap.frames) - 2 * n
            runs[n]["cpu_ms_per_frame_marginal"] = 1e3 * (runs[n]["cpu_s"] - short_cpu) / extra
            runs[n]["startup_cpu_s"] = short_cpu - 2 * n * runs[n]["cpu_ms_per_frame_marginal"] / 1e3
        identical = all(docs[n] == docs[jobs[0]] for n in jobs)
    base = runs[jobs[0]]
    cores = os.cpu_count() or 1
    for n in jobs:
        # frames per second of CPU, times the cores the workers can use: the throughput
        # ratio on otherwise idle cores
        runs[n]["ratio_idle_from_cpu"] = (min(n, cores) * base["cpu_ms_per_frame_marginal"]
                                          / runs[n]["cpu_ms_per_frame_marginal"])
    return {"frames": len(cap.frames), "mgdb_graphs": len(db.graphs), "cores": os.cpu_count(),
            "load_before": list(load_before), "load_after": list(os.getloadavg()),
            "runs": {str(n): r for n, r in runs.items()}, "identical_apart_from_timings": identical,
            "ratio_wall": {str(n): base["wall_s"] / runs[n]["wall_s"] for n in jobs},
            "ratio_steady": {str(n): runs[n]["fps_steady"] / base["fps_steady"] for n in jobs}}


def _run(cap, db, n: int, frames) -> tuple[list, dict]:
    stamps = []
    cpu0, child0, t0 = time.process_time(), _children_cpu_s(), time.perf_counter()
    res = estimate_capture(cap, db, _CONFIG, jobs=n, frames=frames,
                           progress=lambda d, t, f: stamps.append(time.perf_counter()))
    wall = time.perf_counter() - t0
    cpu = time.process_time() - cpu0 + _children_cpu_s() - child0
    # the steady rate leaves out start-up (imports, database, each worker's first
    # frame, which loads the compiled kernels): from the 2N-th frame finished to the last
    k = min(2 * n, len(stamps) - 2)
    steady = (len(stamps) - 1 - k) / (stamps[-1] - stamps[k]) if k >= 0 else float("nan")
    return _strip(res.to_json_dict()), {
        "wall_s": wall, "fps_wall": len(stamps) / wall, "fps_steady": steady, "cpu_s": cpu,
        "cpu_ms_per_frame": 1e3 * cpu / len(stamps), "failed": res.n_failed}


def decode_rows(r: dict) -> list[tuple]:
    """The decode row of the stage table: (stage, paper ms, peer, peer ms, ours ms, ratio)."""
    d = r.get("decode")
    if not d:
        return []
    return [(f"decoding 8 mask PNGs of 1024x768 ({d['decoder']})", None, "PIL (read_mask)",
             d["pil_ms"], d["ours_ms"], d["speedup"])]


def parallel_markdown(r: dict) -> list[str]:
    """The ``--jobs`` section of docs/performance.md."""
    p, d = r.get("parallel"), r.get("decode")
    out = []
    if d:
        out += ["", f"Decoding the 8 mask PNGs of a frame: {d['ours_ms']:.2f} ms ({d['decoder']}; "
                f"CPU {d['ours_cpu_ms']:.2f} ms) against PIL's {d['pil_ms']:.2f} ms (CPU "
                f"{d['pil_cpu_ms']:.2f} ms), {d['speedup']:.1f}x; same arrays, checked on every file."]
    if not p:
        return out
    load = lambda v: " ".join(f"{x:.1f}" for x in v)  # noqa: E731
    out += ["", f"`volcap estimate --jobs N` ({p['frames']} frames from disk, MGDB of "
            f"{p['mgdb_graphs']:,} graphs, {p['cores']} cores; load average {load(p['load_before'])} "
            f"before, {load(p['load_after'])} after; RESULT.json identical apart from `timings_ms`: "
            f"{'yes' if p['identical_apart_from_timings'] else 'NO'}):", "",
            "| jobs | wall (s) | frames/s, whole call | frames/s, steady | throughput vs 1 job "
            "(steady wall) | CPU (s) | start-up CPU (s) | CPU per frame after start-up (ms) | "
            "throughput vs 1 job on idle cores (from CPU) |",
            "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for n, run in p["runs"].items():
        out.append(f"| {n} | {run['wall_s']:.2f} | {run['fps_wall']:.1f} | {run['fps_steady']:.1f} | "
                   f"{p['ratio_steady'][n]:.2f}x | {run['cpu_s']:.2f} | {run['startup_cpu_s']:.2f} | "
                   f"{run['cpu_ms_per_frame_marginal']:.1f} | {run['ratio_idle_from_cpu']:.2f}x |")
    out += ["", "The last column is the one to read on a shared machine: the wall-clock rates "
            "depend on the other load (a `nice`d benchmark gets only the cores' idle time, "
            "however many processes it starts). It is the throughput on idle cores estimated "
            "from CPU time: min(jobs, cores) x the per-frame CPU time of one job / that of "
            "the workers (start-up excluded; it is paid once per worker: imports, the database "
            "through `mgdb.index`, the compiled kernels). Workers run one numba thread each "
            "when there are as many workers as cores. `--executor dask://HOST:PORT` sends the "
            "same frames to a Dask cluster (docs/tutorial.md: starting a scheduler and workers)."]
    return out

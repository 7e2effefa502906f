"""scripts/bench_scaling.py and bench_parallel.py: the databases they time and the report they write."""

from __future__ import annotations

import networkx as nx
import numpy as np
from PIL import Image

from volcap.mgdb.database import Database, ModelGraph


def _db(n: int) -> Database:
    graphs = {}
    for i in range(n):
        g = nx.Graph()
        g.add_node(0, label="BODY", length=0.5 + i / 100, volume=0.7)
        g.add_node(1, label="HEAD", length=0.2, volume=0.1 + i / 1000)
        g.add_edge(0, 1)
        graphs[f"g{i:03d}"] = ModelGraph(f"g{i:03d}", "BODY+HEAD/c0", {"kind": "synthetic"}, g)
    return Database(path="db", name="t", description="", k1=1.0, k2=1.0, graphs=graphs)


def test_subset_is_evenly_spaced_and_capped(load_script):
    bs = load_script("bench_scaling")
    db = _db(10)
    sub = bs.subset_database(db, 4)
    assert list(sub.graphs) == ["g000", "g003", "g006", "g009"]
    assert sub.graphs["g003"] is db.graphs["g003"] and (sub.k1, sub.k3) == (db.k1, db.k3)
    assert len(bs.subset_database(db, 50).graphs) == 10


def test_scaled_copies_are_jittered_within_bounds_originals_untouched(load_script):
    bs = load_script("bench_scaling")
    db = _db(3)
    big = bs.scaled_database(db, 9)
    assert len(big.graphs) == 30 and "c9-g002" in big.graphs
    assert big.graphs["g001"] is db.graphs["g001"]
    assert db.graphs["g001"].graph.nodes[0]["length"] == 0.51
    ratios = [big.graphs[f"c{k}-g001"].graph.nodes[0]["length"] / 0.51 for k in range(1, 10)]
    assert all(abs(r - 1) <= bs.COPY_JITTER for r in ratios) and len(set(ratios)) == 9
    assert big.graphs["c1-g001"].topology == "BODY+HEAD/c0"


def _report():
    stages = {"carve": 5.0, "thinning": 2.0, "match": 1.0}
    return {"scaling": {"frames": 8, "repeats": 2,
                        "pitch": [{"pitch_m": p, "voxels_median": v, "total_ms": t, "total_cpu_ms": t / 2,
                                   "match_ms": 1.0,
                                   "setup_s": 1.0, "stage_median_ms": stages}
                                  for p, v, t in ((0.02, 4000, 30.0), (0.015, 9500, 60.0),
                                                  (0.01, 32000, 200.0))],
                        "db": [{"graphs": n, "match_ms": m, "total_ms": 28 + m, "total_cpu_ms": 20 + m,
                                "stage_median_ms": {}}
                               for n, m in ((23, 0.5), (1000, 1.5), (4715, 2.0), (47150, 9.0))]},
            "decode": {"decoder": "pyspng", "pil_ms": 12.0, "ours_ms": 4.0, "speedup": 3.0,
                       "pil_cpu_ms": 12.0, "ours_cpu_ms": 4.0},
            "parallel": {"frames": 48, "mgdb_graphs": 4715, "cores": 2, "load_before": [1, 1, 1],
                         "load_after": [2, 2, 2], "identical_apart_from_timings": True,
                         "runs": {"1": {"wall_s": 4.0, "fps_wall": 12.0, "fps_steady": 30.0,
                                        "cpu_s": 3.0, "startup_cpu_s": 0.1,
                                        "cpu_ms_per_frame_marginal": 30.0, "ratio_idle_from_cpu": 1.0},
                                  "2": {"wall_s": 3.0, "fps_wall": 16.0, "fps_steady": 57.0,
                                        "cpu_s": 8.0, "startup_cpu_s": 6.5,
                                        "cpu_ms_per_frame_marginal": 31.0,
                                        "ratio_idle_from_cpu": 1.94}},
                         "ratio_steady": {"1": 1.0, "2": 1.9}}}


def test_report_tables_and_log_log_png(tmp_path, load_script):
    bs, bp = load_script("bench_scaling"), load_script("bench_parallel")
    r = _report()
    md = bs.scaling_markdown(r, "figures/scaling.png")
    assert "| 1.5 | 9,500 | 5.00 | 2.00 | 1.00 | 60.00 | 30.00 | 1.0 |" in md
    assert "| 47,150 | 9.00 | 37.00 | 29.00 |" in md and md[-1].endswith("(figures/scaling.png)")
    png = bs.scaling_png(r, tmp_path / "fig" / "scaling.png")
    assert Image.open(png).size[0] > 500
    par = bp.parallel_markdown(r)
    assert "| 2 | 3.00 | 16.0 | 57.0 | 1.90x | 8.00 | 6.50 | 31.0 | 1.94x |" in par
    assert "3.0x" in par[1] and bs.scaling_markdown({}) == []
    assert bp.decode_rows(r)[0][3:6] == (12.0, 4.0, 3.0)
    assert np.isfinite(r["parallel"]["ratio_steady"]["2"])

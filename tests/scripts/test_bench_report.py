"""scripts/bench.py: the report's accuracy section marks the floors where they are not met."""

from __future__ import annotations

import json


def test_accuracy_floors_are_marked_where_not_met(tmp_path, load_script):
    accuracy_section = load_script("bench").accuracy_section
    p = tmp_path / "accuracy.json"
    p.write_text(json.dumps({
        "library_h104_t110": {"topology_rate": 0.85, "label_accuracy": 0.93,
                              "extremity_mean_mm": 30.7, "fps_median": 33.0},
        "walk_every20": {"topology_rate": 0.2, "label_accuracy": 0.89,
                         "extremity_mean_mm": 44.2, "fps_median": 29.98},
        "walk_from10": {"topology_rate": 0.2, "label_accuracy": 0.93,
                        "extremity_mean_mm": 51.4, "fps_median": None},
    }))
    rows = {line.split("|")[1].strip(): [c.strip() for c in line.split("|")[2:-1]]
            for line in accuracy_section(p) if line.startswith("| `")}
    assert rows["`library_h104_t110`"] == ["floor", "85.0% (not met)", "93.0%", "30.7", "33.00"]
    assert rows["`walk_every20`"] == ["floor", "20.0% (reported)", "89.0% (not met)", "44.2",
                                      "29.98 (not met)"]
    assert rows["`walk_from10`"] == ["check", "20.0% (reported)", "93.0%", "51.4 (not met)", "n/a"]
    assert accuracy_section(tmp_path / "missing.json") == []


def test_body_fit_rows_carry_their_floors(load_script):
    bench = load_script("bench")
    e = {"frames": 24, "mgdb": "mgdb", "mgdb_graphs": 10, "total_median_ms": 20.0,
         "total_p95_ms": 25.0, "fps_one_core": 50.0, "decode_8_masks_median_ms": 10.0,
         "stage_median_ms": {"carve": 5.0, "body": 7.5}}
    report = {"machine": {k: "x" for k in ("cpu", "cores", "python", "numpy", "numba", "open3d",
                                             "scikit-image", "system", "date")},
              "end_to_end": e, "end_to_end_body": e}
    rows = {r[0]: r for r in bench._rows(report)}
    assert rows["body fit, all start poses (--joints body)"][4] == 7.5
    assert rows["body fit, all start poses (--joints body)"][6] == "<= 5 ms, one core"
    assert rows["end to end, one core, --joints body"][6] == ">= 60 fps"
    assert rows["body fit, all start poses (--joints body)"][7] is False
    assert rows["end to end, one core, --joints body"][7] is False      # 50 fps
    md = bench.markdown_report(report)
    assert "body fit 7.5 ms" in md and "floor 60 fps not met" in md
    assert "| >= 60 fps | **no** |" in md


def test_each_floor_is_checked_against_its_own_value(load_script):
    bench = load_script("bench")
    floor = bench._floor
    assert floor(1.9, 41.0, ms=2.0, x=40.0) == ("<= 2 ms, >= 40x", True)
    assert floor(2.1, 41.0, ms=2.0, x=40.0)[1] is False
    assert floor(1.9, 39.0, ms=2.0, x=40.0)[1] is False
    assert floor(1.9, None, ms=2.0, x=40.0)[1] is False          # no peer measured: not met
    assert floor(9.0, None, fps=100.0) == (">= 100 fps", True)
    assert floor(9.0, None, fps=100.0, rate=95.0)[1] is False
    assert floor(12.0, None, ms=5.0, note=", one core") == ("<= 5 ms, one core", False)
    assert floor(3.0, 2.0) == ("", None)
    decode = {"decode": {"decoder": "pyspng", "pil_ms": 60.0, "ours_ms": 4.0, "speedup": 15.0}}
    (row,) = [r for r in bench._rows(decode) if r[0].startswith("decoding")]
    assert row[6:] == ("<= 5 ms", True)

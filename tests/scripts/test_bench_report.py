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

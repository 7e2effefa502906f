"""The floors ``make bench`` checks, in one place for every benchmark script.

Milliseconds unless the name says a ratio (``_vs_``: times faster than the peer on
the same input) or a rate (``fps``: frames per second). They are the current
targets, the strictest where two rounds of work set one; docs/performance.md
lists each with whether this machine meets it.
"""

FLOORS = {"carve_ms": 2.0, "carve_vs_open3d": 40.0, "cleanup_ms": 1.0, "thin_ms": 1.5,
          "thin_vs_skimage": 3.0, "graph_ms": 1.5, "graph_vs_skan": 1.0, "ged_vs_networkx": 100.0,
          "db23_ms": 2.0, "db1000_ms": 50.0, "shipped_query_ms": 1.0, "shipped_query_p99_ms": 5.0,
          "labels_joints_ms": 2.0, "fps": 100.0, "body_fit_ms": 5.0, "fps_body": 60.0,
          "synth_frame_ms": 200.0, "decode_ms": 5.0}

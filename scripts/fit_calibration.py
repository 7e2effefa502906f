"""Fit the reference numbers of body calibration (``CalibrationParams``) on train captures.

Each capture is run through the default pipeline up to the polyline joints, as
``volcap calibrate`` does; the free-extremity geodesics and limb radii of all its
frames are collected (``volcap.body.calibrate.extremity_geodesics``, ``limb_radii``).
A geodesic reference is fitted over captures as ``median / height = g + b (thickness
- 1)`` (least squares; ``b`` = 0 when all captures have one thickness), the scales
read from each capture's ground truth; a radius reference is the mean over captures
of the median divided by height x thickness. Use train/ captures only
(docs/joints.md, *Body dimensions*)::

    python scripts/fit_calibration.py CAPTURE [CAPTURE ...]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from volcap.body.calibrate import CalibrationParams, extremity_geodesics, limb_radii  # noqa: E402
from volcap.defaults import default_mgdb  # noqa: E402
from volcap.estimate import labelled_graphs  # noqa: E402
from volcap.io.capture import open_capture  # noqa: E402
from volcap.mgdb.database import load_database  # noqa: E402


def measure(path: Path, db) -> dict:
    """Per-kind medians (metres) of one capture, divided by its body's scales."""
    cap = open_capture(path)
    body = cap.gt(cap.frames[0]).get("body") or {}
    h = float(body.get("height_scale", 1.0))
    t = float(body.get("thickness_scale", 1.0))
    geo: dict[str, list[float]] = {}
    rad: dict[str, list[float]] = {"arm": [], "leg": []}
    for graph, labels in labelled_graphs(cap, db, frames=cap.frames):
        for k, v in extremity_geodesics(graph, labels).items():
            geo.setdefault(k, []).extend(v)
        for k, v in limb_radii(graph, labels).items():
            rad[k].extend(v)
    return {"capture": str(path), "height_scale": h, "thickness_scale": t,
            "geodesic": {k: (len(v), float(np.median(v)) / h) for k, v in geo.items() if v},
            "radius": {k: (len(v), float(np.median(v)) / (h * t)) for k, v in rad.items() if v}}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("captures", nargs="+", type=Path)
    p.add_argument("--mgdb", default=None)
    a = p.parse_args(argv)
    db = load_database(a.mgdb or default_mgdb())
    per = [measure(c, db) for c in a.captures]
    kinds = [k for k, _ in CalibrationParams().geodesic_ref_m]
    refs, slopes = [], []
    for k in kinds:
        rows = [(m["thickness_scale"] - 1.0, m["geodesic"][k][1]) for m in per if k in m["geodesic"]]
        x, y = np.array(rows).T
        if np.ptp(x) > 0:
            b, g = np.polyfit(x, y, 1)
        else:
            b, g = 0.0, float(np.mean(y))
        refs.append((k, round(float(g), 4)))
        slopes.append((k, round(float(b), 4)))
    out = {"captures": per, "geodesic_ref_m": refs, "geodesic_thickness_slope_m": slopes,
           "radius_ref_m": [(k, round(float(np.mean([m["radius"][k][1] for m in per
                                                      if k in m["radius"]])), 4))
                            for k in ("arm", "leg")]}
    for m in per:
        print(json.dumps(m))
    print(json.dumps({k: v for k, v in out.items() if k != "captures"}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

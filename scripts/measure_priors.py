"""Measure the arc-length fractions of the joint priors on synthetic captures.

The polyline fit (:func:`volcap.joints.polyline.fit_polyline`) pulls each inner vertex
towards a prior arc-length fraction of the curve it is fitted to
(:attr:`volcap.joints.params.JointFitParams.label_priors`). This script measures those fractions
where the fit uses them: on the joined skeleton curves, tips included, of
captures estimated with the shipped MGDB. Every ground-truth joint is projected
onto the curve of its limb and its arc-length fraction recorded. Only curves whose
distal end lies within 6 cm of the true extremity count (a clean limb, not a
contact or a mislabelled branch). The last row is a check, not a prior: how far
the estimated ``head_top`` (the top of the head's volume) lies in front of the
true one (the crown of the skin) along the facing the feet give, in mm; it should
be near 0.

Measure on the *training* body shapes (those ``make mgdb`` builds the database
from), never on the held-out evaluation captures of ``scripts/accuracy.py``:

    .venv/bin/synth render --pose all --height-scale 0.95 --thickness-scale 1.0 /tmp/cal/a
    .venv/bin/synth render --pose all --height-scale 1.08 --thickness-scale 1.35 /tmp/cal/b
    .venv/bin/synth render --random 80 --seed 7 --thickness-scale 1.2 /tmp/cal/c
    .venv/bin/python scripts/measure_priors.py /tmp/cal/a /tmp/cal/b /tmp/cal/c
"""
import argparse
import sys
from collections import defaultdict
from pathlib import Path

# Run as a script (python scripts/measure_priors.py), not installed: the repository root
# goes first on sys.path so that volcap and synth import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

import numpy as np

from volcap.io.capture import open_capture
from volcap.labels import label_base
from volcap.mgdb.database import load_database
from volcap.pipeline import Pipeline

#: Ground-truth joints along each limb's curve, proximal -> distal.
CHAINS = {"LEG": ("pelvis", "hip", "knee", "ankle", "foot"),
          "ARM": ("chest", "shoulder", "elbow", "wrist", "hand"),
          "HEAD": ("chest", "neck", "head_top")}
CLEAN_END_M = 0.06


def arc_fraction(curve: np.ndarray, x: np.ndarray) -> tuple[float, float]:
    """Arc-length fraction of the point of ``curve`` nearest ``x``, and that distance."""
    a, b = curve[:-1], curve[1:]
    d = b - a
    seg = np.linalg.norm(d, axis=1)
    t = np.clip(((x - a) * d).sum(1) / np.maximum(seg ** 2, 1e-12), 0.0, 1.0)
    dist = np.linalg.norm(a + t[:, None] * d - x, axis=1)
    i = int(np.argmin(dist))
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    return float((arc[i] + t[i] * seg[i]) / arc[-1]), float(dist[i])


def _head_offset(joints, gt, out) -> None:
    """The estimated head_top minus the true one along the facing the feet give (mm)."""
    from volcap.joints.facing import facing_from_feet

    if "head_top" not in joints.positions:
        return
    facing = facing_from_feet(joints.curves, joints.point_names)
    if facing is None:
        return
    e = joints.positions["head_top"] - gt["head_top"]
    out[("facing", "head_top forward offset (mm)")].append((float(e @ facing) * 1000.0, 0.0))


def measure(capture_dirs, mgdb="mgdb") -> dict:
    from volcap.matching.completion import complete_limbs
    from volcap.joints.fit import fit_joints
    from volcap.matching.edit_distance import label_branches, match

    db = load_database(mgdb)
    out = defaultdict(list)
    for cdir in capture_dirs:
        cap = open_capture(cdir)
        pipe = Pipeline(cap.rig)
        for fr in cap.frames:
            res = pipe.skeleton(cap.masks(fr))
            gt = {k: np.asarray(v, float) for k, v in cap.gt(fr)["joints"].items()}
            best = match(res.graph, db, k=2)[0]
            labels = complete_limbs(res.graph, label_branches(
                res.graph, db.graphs[best.model_id].graph, best.mapping))
            joints = fit_joints(res.graph, labels)
            _head_offset(joints, gt, out)
            for name, curve in joints.curves.items():
                base = label_base(name.split("#")[0])
                if base not in CHAINS or len(curve) < 2:
                    continue
                if base == "HEAD" and joints.point_names[name][-1] != "head_top":
                    continue
                end = joints.polylines[name][-1]
                chain = CHAINS[base]
                sides = ("",) if base == "HEAD" else ("_l", "_r")
                side = min(sides, key=lambda s: np.linalg.norm(gt[chain[-1] + s] - end))
                if np.linalg.norm(gt[chain[-1] + side] - end) > CLEAN_END_M:
                    continue
                for jn in chain:
                    key = jn if jn in ("pelvis", "chest", "neck", "head_top") else jn + side
                    out[(base, jn)].append(arc_fraction(curve, gt[key]))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("captures", nargs="+", help="capture directories with gt/")
    ap.add_argument("--mgdb", default="mgdb")
    args = ap.parse_args(argv)
    rows = measure(args.captures, args.mgdb)
    print("| label | joint | n | fraction median (facing row: mm) | IQR | distance to curve, "
          "median (mm) |")
    print("|---|---|---|---|---|---|")
    for (base, jn), v in sorted(rows.items()):
        v = np.asarray(v)
        q1, q3 = np.percentile(v[:, 0], [25, 75])
        print(f"| {base} | {jn} | {len(v)} | {np.median(v[:, 0]):.3f} | {q1:.3f}-{q3:.3f} "
              f"| {1000 * np.median(v[:, 1]):.0f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

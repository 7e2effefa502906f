"""Measure the trunk's section (``volcap.body.skeleton.TRUNK_SECTION_RATIOS``) on train captures.

The body model's trunk is the spine bone's capsule, of half width ``r_spine``
(calibrated: the reference body's radius times length scale times thickness). For
every frame of each capture (``synth render`` output with ground truth), the carved
and cleaned hull (the pipeline's own) is taken where it is trunk: hull voxels whose
nearest ground-truth voxel is labelled ``torso``, between 15 % and 85 % of the way
from the rig's pelvis to its chest joint. In the rig's trunk frame (x from the right
to the left hips and shoulders, z pelvis to chest, y = z x x towards the back) the
script takes the 95th percentile of |x| (half width), of -y (front) and of y (back),
each divided by the capture's calibrated ``r_spine``; per capture the median over
frames, then the mean over captures. Half depth = (front + back) / 2, the centre's
offset in front of the axis = (front - back) / 2::

    python scripts/fit_trunk_section.py CAPTURE [CAPTURE ...] [--mgdb DIR]

Nothing here enters the estimate: the printed ratios are pasted into
``TRUNK_SECTION_RATIOS`` and the defaults of ``BodyDims``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from volcap.estimate import calibrate_capture, calibration_frames  # noqa: E402
from volcap.io.capture import open_capture  # noqa: E402
from volcap.mgdb.database import load_database  # noqa: E402
from volcap.pipeline import Pipeline, PipelineConfig, _Timer  # noqa: E402


def trunk_frame(joints: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float]:
    """Origin (the pelvis), left, back and up unit vectors, and the pelvis-chest length."""
    p = {k: np.asarray(v, float) for k, v in joints.items()}
    up = p["chest"] - p["pelvis"]
    length = float(np.linalg.norm(up))
    up /= length
    left = (p["hip_l"] - p["hip_r"]) + (p["shoulder_l"] - p["shoulder_r"])
    left -= up * (left @ up)
    left /= np.linalg.norm(left)
    return p["pelvis"], left, np.cross(up, left), up, length


def capture_ratios(path: str, db) -> tuple[np.ndarray, int]:
    """Median over the capture's frames of (half width, front, back) / calibrated r_spine."""
    cap = open_capture(path)
    frames = [f for f in cap.frames if cap.has_gt(f)]
    config = PipelineConfig(joint_mode="body", k3=float(db.k3))
    dims = calibrate_capture(cap, db, config, frames=calibration_frames(frames)).dims
    pipe = Pipeline(cap.rig, db, config, dims=dims)
    rows = []
    for fr in frames:
        try:
            hull = pipe.skeleton(cap.masks(fr), _Timer()).skeleton.volume.occupied_centers()
        except RuntimeError:  # the body outside the common field of view
            continue
        vol, lab, names = cap.gt_volume(fr)
        _, nearest = cKDTree(vol.occupied_centers()).query(hull)
        origin, left, back, up, length = trunk_frame(cap.gt(fr)["joints"])
        d = hull - origin
        t = d @ up
        torso = (lab[vol.occupancy][nearest] == names.index("torso")) \
            & (t > 0.15 * length) & (t < 0.85 * length)
        if torso.sum() < 20:
            continue
        u, v = d[torso] @ left, d[torso] @ back
        rows.append([np.quantile(np.abs(u), 0.95), np.quantile(-v, 0.95), np.quantile(v, 0.95)])
    return np.median(np.array(rows), axis=0) / dims.r_spine, len(rows)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("captures", nargs="+")
    ap.add_argument("--mgdb", default=str(Path(__file__).resolve().parent.parent / "mgdb"))
    args = ap.parse_args(argv)
    db = load_database(args.mgdb)
    all_r = []
    print("| capture | frames | half width | front | back |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for path in args.captures:
        r, n = capture_ratios(path, db)
        all_r.append(r)
        print(f"| {Path(path).name} | {n} | {r[0]:.2f} | {r[1]:.2f} | {r[2]:.2f} |")
    w, front, back = np.mean(all_r, axis=0)
    print(f"\nmean: half width {w:.2f}, half depth {(front + back) / 2:.2f}, "
          f"centre {(front - back) / 2:.2f} in front of the axis (times r_spine)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

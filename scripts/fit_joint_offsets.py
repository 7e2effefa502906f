"""Fit the joint regressor's offsets (``volcap.body.regressor.JOINT_OFFSETS_M``) on train captures.

For each (capture, RESULT.json) pair of ``volcap estimate --joints body --no-track``
on a train/ capture rendered by ``synth render`` (ground truth version 3), every
fitted pose is re-run through forward kinematics with the result's body; for each
inner joint whose fitted position lies within ``--max-error`` of the truth, the
truth's position in the frame of the bone ending at that joint, minus the fitted
joint's, divided by the body's length scale, is one sample. The offset is the
per-axis median over all samples of all captures; a left and right pair shares one
offset (the body model is symmetric): the mean of the two, mirrored across the
body's sagittal plane (x = the person's left); a joint on that plane (pelvis, chest,
neck) has no sideways offset. Prints the table to paste::

    python scripts/fit_joint_offsets.py CAPTURE RESULT.json [CAPTURE RESULT.json ...]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from volcap.body.frame import pose_from_fields  # noqa: E402
from volcap.body.regressor import length_scale  # noqa: E402
from volcap.body.skeleton import JOINTS, forward_kinematics, rest_offsets  # noqa: E402
from volcap.export.body_motion import body_dims  # noqa: E402

#: Joints the regressor moves: every joint but the extremities.
INNER = tuple(n for n in JOINTS if n not in ("head_top", "hand_l", "hand_r", "foot_l", "foot_r"))


def samples(capture: Path, result: Path, max_error_m: float) -> dict[str, list]:
    doc = json.loads(result.read_text())
    dims = body_dims(doc, str(result))
    off, s = rest_offsets(dims), length_scale(dims)
    out: dict[str, list] = {n: [] for n in INNER}
    for rec in doc["frames"]:
        if not rec.get("pose"):
            continue
        gt_file = capture / "gt" / f"{rec['frame']:06d}.json"
        truth = json.loads(gt_file.read_text())["joints"]
        pos, W = forward_kinematics(pose_from_fields(rec), off)
        for n in INNER:
            j = JOINTS.index(n)
            if n in truth:
                e = np.asarray(truth[n], float) - pos[j]
                if np.linalg.norm(e) < max_error_m:
                    out[n].append(W[j].T @ e / s)
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("pairs", nargs="+", help="CAPTURE RESULT.json pairs")
    p.add_argument("--max-error", type=float, default=0.15, metavar="M",
                   help="leave out fitted joints farther than this from the truth (metres)")
    a = p.parse_args(argv)
    if len(a.pairs) % 2:
        p.error("expected CAPTURE RESULT.json pairs")
    acc: dict[str, list] = {n: [] for n in INNER}
    for cap, res in zip(a.pairs[::2], a.pairs[1::2]):
        for n, v in samples(Path(cap), Path(res), a.max_error).items():
            acc[n] += v
    med = {n: np.median(np.array(v), axis=0) if v else np.zeros(3) for n, v in acc.items()}
    mirror = np.array([-1.0, 1.0, 1.0])
    for n in INNER:
        if not n.endswith(("_l", "_r")):
            med[n][0] = 0.0
        if n.endswith("_l"):
            med[n] = 0.5 * (med[n] + mirror * med[n[:-1] + "r"])
            med[n[:-1] + "r"] = mirror * med[n]
    for n in INNER:
        m = med[n]
        print(f'    "{n}": ({m[0]:.4f}, {m[1]:.4f}, {m[2]:.4f}),  # n={len(acc[n])}')
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

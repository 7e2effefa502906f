"""Round trip: a motion exported as BVH, rendered again by `synth render --bvh` and
estimated again by `volcap estimate`, comes back as the same poses.

The source is the ground truth of frames of a CMU training clip (a rigid rig's joints,
as a perfect estimate would give). Rendering the exported file re-poses the same
default body, so its ground truth must repeat the source's joints (pelvis-relative:
synth's retargeting reads CMU-named files in CMU units, which moves the root), and
the estimate of the new capture must be as close to them as estimates are to truth
(README: MPJPE 47-83 mm).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from synth.cli import main as synth
from tests.export.truth import result_from_truth
from volcap.cli import main as volcap
from volcap.io.capture import open_capture

pytestmark = pytest.mark.slow   # renders and estimates three frames: a few minutes
COMPARED = ("head_top", "neck", "chest", "shoulder", "elbow", "hand", "hip", "knee", "foot")


def _relative(joints):
    p = np.asarray(joints["pelvis"], float)
    return {k: np.asarray(v, float) - p for k, v in joints.items()}


def _side_free_errors(est, truth):
    """Per joint error (m), each limb pair matched to the truth's sides the better way."""
    out = {}
    for base in COMPARED:
        if base in truth:
            if base in est:
                out[base] = float(np.linalg.norm(est[base] - truth[base]))
            continue
        pairs = []
        for a, b in (("_a", "_b"), ("_b", "_a")):
            if base + a in est and base + b in est:
                pairs.append([np.linalg.norm(est[base + a] - truth[base + "_l"]),
                              np.linalg.norm(est[base + b] - truth[base + "_r"])])
        if pairs:
            best = min(pairs, key=sum)
            out[base + "_l"], out[base + "_r"] = map(float, best)
    return out


def test_export_render_estimate_round_trip(gt_joints, tmp_path):
    source = gt_joints[::2]                       # frames 0, 40, 80 of the clip
    doc = result_from_truth(source)
    for rec in doc["frames"]:                     # a side-aware source: _l/_r names
        rec["joints"] = {k: [float(v) for v in p] for k, p in source[rec["frame"]].items()}
    (tmp_path / "src.json").write_text(json.dumps(doc))
    bvh = tmp_path / "motion.bvh"
    assert volcap(["export", str(tmp_path / "src.json"), "--bvh", str(bvh),
                   "--naming", "cmu-motionbuilder", "--fps", "3"]) == 0
    assert synth(["render", str(tmp_path / "cap"), "--bvh", str(bvh)]) == 0
    cap = open_capture(tmp_path / "cap")
    assert cap.frames == [0, 1, 2]
    # 1. the re-rendered body repeats the source's pose
    for k in cap.frames:
        again, truth = _relative(cap.gt(k)["joints"]), _relative(source[k])
        err = {n: np.linalg.norm(again[n] - truth[n]) for n in truth}
        # legs come back exactly; the spine, neck and collars of the rig are several
        # bones where the export has one (measured: chest and head 2.3 cm, shoulders to
        # wrists 7 cm, hands up to 10 cm: the rig's collar does not start at the chest)
        for name in ("hip_l", "hip_r", "knee_l", "knee_r", "ankle_l", "ankle_r"):
            assert err[name] < 1e-3, (name, err[name])
        assert max(err[n] for n in ("chest", "neck", "head_top")) < 0.04, err
        assert max(err.values()) < 0.12, err
        assert np.median(list(err.values())) < 0.04, err
    # 2. and its estimate is as close to the source as estimates are to truth
    assert volcap(["estimate", str(tmp_path / "cap"), "--out", str(tmp_path / "r.json"),
                   "--quiet"]) == 0
    result = json.loads((tmp_path / "r.json").read_text())
    errors = []
    for rec in result["frames"]:
        errors += list(_side_free_errors(_relative(rec["joints"]), _relative(source[rec["frame"]])).values())
    assert len(errors) >= 30
    assert np.median(errors) < 0.08, np.round(errors, 3)

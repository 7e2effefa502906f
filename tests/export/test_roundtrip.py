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
#: How much worse (m, median joint error) the estimate of the exported motion may be
#: than the estimate of the original capture.
SLACK_M = 0.03
COMPARED = ("head_top", "neck", "chest", "shoulder", "elbow", "hand", "hip", "knee", "foot")


def _aligned(est, truth):
    """Both relative to the mean of the joints they share (sides free: a limb counts
    only when the estimate has both instances), so a misplaced pelvis does not count."""
    names = []
    for name in est:
        base, side = (name[:-2], name[-2:]) if name[-2:] in ("_a", "_b") else (name, "")
        if not side and name in truth:
            names.append((name, [name]))
        elif side == "_a" and base + "_b" in est and base + "_l" in truth:
            names.append((name, [base + "_l", base + "_r"]))
            names.append((base + "_b", []))
    e = np.mean([est[n] for n, _ in names], axis=0)
    t = np.mean([truth[m] for _, ms in names for m in ms], axis=0)
    return ({k: np.asarray(v, float) - e for k, v in est.items()},
            {k: np.asarray(v, float) - t for k, v in truth.items()})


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
        if base + "_l" not in truth or base + "_r" not in truth:
            continue
        for a, b in (("_a", "_b"), ("_b", "_a")):
            if base + a in est and base + b in est:
                pairs.append([np.linalg.norm(est[base + a] - truth[base + "_l"]),
                              np.linalg.norm(est[base + b] - truth[base + "_r"])])
        if pairs:
            best = min(pairs, key=sum)
            out[base + "_l"], out[base + "_r"] = map(float, best)
    return out


def test_export_render_estimate_round_trip(gt_joints, train_clip, tmp_path):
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
        # legs come back to within a few mm: their directions are the file's, but the
        # pelvis halves (girdles, synth.retarget.GIRDLE_BONES) take the rig's own rest
        # direction turned by the file's hip joint, and the exported skeleton's rest
        # girdle is the source's, a little off the rig's (measured 4.5 mm); the
        # spine, neck and collars of the rig are several bones where the export has one
        # (measured: chest and head 2.3 cm, shoulders to wrists 7 cm, hands up to 10 cm:
        # the rig's collar does not start at the chest)
        for name in ("hip_l", "hip_r", "knee_l", "knee_r", "ankle_l", "ankle_r"):
            assert err[name] < 0.008, (name, err[name])
        assert max(err[n] for n in ("chest", "neck", "head_top")) < 0.04, err
        assert max(err.values()) < 0.12, err
        assert np.median(list(err.values())) < 0.04, err
    # 2. its estimate is as close to the source as the estimate of the original capture
    #    (the same poses rendered from the clip itself) is: the export loses nothing the
    #    estimator would see
    assert synth(["render", str(tmp_path / "orig"), "--bvh", str(train_clip), "--frames", "0:120:40"]) == 0
    medians = {}
    for name in ("orig", "cap"):
        # the paper's joints, scored sides free: the export must keep what the hull shows
        assert volcap(["estimate", str(tmp_path / name), "--out", str(tmp_path / f"{name}.json"),
                       "--joints", "polyline", "--quiet"]) == 0
        errors = []
        records = json.loads((tmp_path / f"{name}.json").read_text())["frames"]
        assert [r["frame"] for r in records] == ([0, 40, 80] if name == "orig" else [0, 1, 2])
        for rec, truth in zip(records, source):
            est, truth = _aligned(rec["joints"], truth)
            errors += list(_side_free_errors(est, truth).values())
        assert len(errors) >= 30
        medians[name] = float(np.median(errors))
    print("round trip: median joint error against the source (m)", medians)
    assert medians["cap"] <= medians["orig"] + SLACK_M, medians

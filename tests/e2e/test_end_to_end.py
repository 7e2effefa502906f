"""End to end on synthetic ground truth: render -> carve -> thin -> match -> labels -> joints.

The database is built in the test from *other* poses than the ones estimated, with
the same `mgdb generate` code a user runs; the captures are rendered by `synth`.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from volcap.hull.cameras import studio8
from volcap.cli import main as volcap
from volcap.evaluation.metrics import evaluate

DB_POSES = "a_pose,rest,arms_raised,walk_l,knee_raised_r,legs_together,arms_on_body,hands_clasped"
FREE_POSES = ["t_pose", "knee_raised_l", "arm_raised_l"]

# Builds a database from 16 rendered poses and estimates 3 rendered frames: minutes.
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    from mgdb_tools.cli import main as mgdb
    from synth.frames import iter_library_frames, write_capture

    root = tmp_path_factory.mktemp("e2e")
    assert mgdb(["generate", str(root / "db"), "--poses", DB_POSES, "--quiet",
                 "--height-scales", "0.97,1.03"]) == 0
    write_capture(root / "cap", list(iter_library_frames(FREE_POSES)), rig=studio8(),
                  progress=False)
    out = root / "result.json"
    assert volcap(["estimate", str(root / "cap"), "--mgdb", str(root / "db"),
                   "--out", str(out), "--quiet", "--figures", str(root / "fig")]) == 0
    return root, json.loads(out.read_text())


def test_every_branch_of_free_limb_poses_is_labelled_correctly(setup):
    root, result = setup
    from volcap.io.capture import open_capture
    cap = open_capture(root / "cap")
    for rec in result["frames"]:
        assert "error" not in rec, rec.get("error")
        truth = sorted(set(cap.gt(rec["frame"])["gt_branch_labels"]) - {"UNLABELED"})
        got = sorted({b["label"] for b in rec["branches"]} - {"UNLABELED"})
        assert got == truth == ["ARM_A", "ARM_B", "BODY", "HEAD", "LEG_A", "LEG_B"], rec["frame"]
        # big branches are never left unlabelled: only whiskers may be
        assert all(b["volume"] < 0.02 for b in rec["branches"] if b["label"] == "UNLABELED")


def test_joints_within_10_cm(setup):
    root, _ = setup
    report = evaluate(root / "cap", root / "result.json")
    for fm in report.frames:
        errors = fm.joint_errors_mm
        for name in ("head_top", "hand_l", "hand_r", "foot_l", "foot_r", "elbow_l", "elbow_r",
                     "pelvis", "shoulder_l", "shoulder_r"):
            assert errors[name] < 100.0, (fm.pose, name, errors[name])
        assert fm.topology_correct
        assert fm.label_correct / fm.label_total >= 0.9


def test_figures_are_written(setup):
    root, result = setup
    from PIL import Image
    for rec in result["frames"]:
        img = np.asarray(Image.open(root / "fig" / f"frame_{rec['frame']:06d}.png").convert("RGB"))
        assert img.shape[0] > 200 and img.shape[1] > 400
        assert len(np.unique(img.reshape(-1, 3), axis=0)) > 10

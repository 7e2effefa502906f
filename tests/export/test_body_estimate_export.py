"""A real body fit exported: render 3 frames of a CMU training clip, `volcap estimate
--joints body`, `volcap export --bvh --glb`, and read both back.

The BVH's joints (synth's reader and the forward kinematics of test_bvh.py) and the
GLB's animated joint nodes must be the estimate's joints within 1 mm: the export
writes the fit's own rotations on its calibrated bones, so nothing is re-solved.
"""

from __future__ import annotations

import json

import numpy as np
import pygltflib
import pytest

from synth.bvh import read_bvh
from synth.frames import iter_bvh_frames, write_capture
from tests.export.test_body_export import _globals
from tests.export.test_bvh import own_fk, _to_world
from volcap.body.frame import pose_from_fields
from volcap.body.regressor import JOINT_OFFSETS_M, regress_joints
from volcap.body.skeleton import JOINTS, forward_kinematics, rest_offsets
from volcap.cli import main as volcap
from volcap.export.body_motion import body_dims
from volcap.hull.cameras import studio8

pytestmark = pytest.mark.slow    # renders 3 frames and estimates them: a minute or two


@pytest.fixture(scope="module")
def estimate(train_clip, tmp_path_factory):
    root = tmp_path_factory.mktemp("body_export")
    write_capture(root / "cap", list(iter_bvh_frames(train_clip, "0:120:40")), rig=studio8(),
                  progress=False)
    out = root / "RESULT.json"
    assert volcap(["estimate", str(root / "cap"), "--joints", "body", "--out", str(out),
                   "--quiet"]) == 0
    return root, out, json.loads(out.read_text())


def test_estimated_body_exports_its_joints_within_1mm(estimate, capsys):
    root, result, doc = estimate
    assert all("pose" in rec for rec in doc["frames"]) and "bones_m" in doc["body"]
    assert volcap(["export", str(result), "--bvh", str(root / "m.bvh"), "--glb", str(root / "m.glb"),
                   "--fps", "120", "--units", "cm"]) == 0
    assert "body rotations" in capsys.readouterr().out
    assert "body fit's own rotations" in (root / "m.bvh.gaps.txt").read_text()
    mo = read_bvh(root / "m.bvh")
    gltf = pygltflib.GLTF2().load(str(root / "m.glb"))
    to_world = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])
    assert mo.n_frames == len(doc["frames"]) == 3
    worst_bvh = worst_glb = 0.0
    for r, rec in enumerate(doc["frames"]):
        ours, _ = mo.fk(r)
        mine = own_fk(mo, r)
        g = _globals(gltf, r)
        nodes = {gltf.nodes[j].name: to_world @ g[j][:3, 3] for j in gltf.skins[0].joints}
        assert len(rec["joints"]) == 20
        # extremities reported as the hull's surface tips are not the skeleton's ends:
        # the export carries the fitted skeleton, whose end bones keep their lengths
        tips = set(rec["surface_tips"])
        assert tips <= {"head_top", "hand_l", "hand_r", "foot_l", "foot_r"}
        # regressed joints are the fitted skeleton's moved by the regressor's offsets:
        # the export carries the fitted skeleton, the result's joints are its regression
        pose, dims = pose_from_fields(rec), body_dims(doc)
        fitted, _ = forward_kinematics(pose, rest_offsets(dims))
        regressed = regress_joints(pose, dims)
        assert set(rec["regressed"]) == set(JOINT_OFFSETS_M) and not tips & set(rec["regressed"])
        skeleton = {}
        for name, xyz in rec["joints"].items():
            j = JOINTS.index(name)
            if name not in tips:
                assert np.allclose(xyz, regressed[j], atol=2e-5), name
            skeleton[name] = fitted[j] if name in rec["regressed"] else np.asarray(xyz)
        for name, xyz in skeleton.items():
            a = _to_world(ours[mo.joint_index(name)], "cm", "y")
            b = _to_world(mine[name], "cm", "y")
            assert np.allclose(a, b, atol=1e-9)
            if name in tips:
                continue
            worst_bvh = max(worst_bvh, float(np.linalg.norm(b - xyz)))
            worst_glb = max(worst_glb, float(np.linalg.norm(nodes[name] - xyz)))
    assert worst_bvh < 1e-3 and worst_glb < 1e-3, (worst_bvh, worst_glb)
    # the hierarchy is the calibrated body: thigh and forearm offsets are its bones (cm)
    bones = doc["body"]["bones_m"]
    assert np.linalg.norm(mo.offsets[mo.joint_index("knee_l")]) == pytest.approx(100 * bones["thigh"], abs=1e-3)
    assert np.linalg.norm(mo.offsets[mo.joint_index("wrist_r")]) == pytest.approx(100 * bones["forearm"], abs=1e-3)

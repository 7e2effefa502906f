"""BVH export: the file read back (synth's reader and a forward kinematics written here)
reproduces the estimate's joints; gaps are interpolated and listed; CMU names retarget."""

from __future__ import annotations

import math

import numpy as np
import pytest

from synth.bvh import read_bvh
from scipy.spatial.transform import Rotation

from synth.retarget import detect_table
from tests.export.truth import RIGID, rigid_copy
from volcap.export.bvh import write_bvh
from volcap.export.ik import solve_skeleton
from volcap.export.motion import motion_from_positions

# exported name -> estimated joint, written out here rather than taken from the code
MB = {"Hips": "pelvis", "LeftUpLeg": "hip_l", "RightUpLeg": "hip_r", "LeftLeg": "knee_l",
      "RightLeg": "knee_r", "LeftFoot": "ankle_l", "RightFoot": "ankle_r", "LeftToeBase": "foot_l",
      "RightToeBase": "foot_r", "Spine2": "chest", "Head": "neck", "Head_End": "head_top",
      "LeftArm": "shoulder_l", "RightArm": "shoulder_r", "LeftForeArm": "elbow_l",
      "RightForeArm": "elbow_r", "LeftHand": "wrist_l", "RightHand": "wrist_r",
      "LeftFingerBase": "hand_l", "RightFingerBase": "hand_r"}
MAX = {"Hips": "pelvis", "LeftHip": "hip_l", "LeftKnee": "knee_l", "LeftAnkle": "ankle_l",
       "LeftToe": "foot_l", "Chest2": "chest", "Head": "neck", "Head_End": "head_top",
       "LeftShoulder": "shoulder_l", "LeftElbow": "elbow_l", "LeftWrist": "wrist_l",
       "LFingers": "hand_l", "RightShoulder": "shoulder_r", "RFingers": "hand_r"}


def _rot(axis: str, deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return {"X": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
            "Y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "Z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]


def own_fk(motion, frame: int) -> dict:
    """Joint positions of one frame: channels applied in file order, parents first."""
    values = iter(motion.frames[frame])
    pos, rot = {}, {}
    for j, name in enumerate(motion.joints):
        off = motion.offsets[j].copy()
        r = np.eye(3)
        for ch in motion.channels[j]:
            v = next(values)
            if ch.endswith("position"):
                off["XYZ".index(ch[0])] += v
            else:
                r = r @ _rot(ch[0], v)
        p = motion.parents[j]
        pos[name] = off if p < 0 else pos[motion.joints[p]] + rot[motion.joints[p]] @ off
        rot[name] = r if p < 0 else rot[motion.joints[p]] @ r
    return pos


def _to_world(p, units, up):
    p = np.asarray(p, float) * (0.01 if units == "cm" else 1.0)
    return np.array([p[0], -p[2], p[1]]) if up == "y" else p


def _errors(bvh_path, est, names, units, up):
    mo = read_bvh(bvh_path)
    worst = {}
    for r in range(mo.n_frames):
        ours, _ = mo.fk(r)
        mine = own_fk(mo, r)
        for bvh_name, joint in names.items():
            if bvh_name not in mo.joints:
                continue
            a = _to_world(ours[mo.joint_index(bvh_name)], units, up)
            b = _to_world(mine[bvh_name], units, up)
            assert np.allclose(a, b, atol=1e-9)
            e = float(np.linalg.norm(a - est[r][joint]))
            worst[joint] = max(worst.get(joint, 0.0), e)
    return mo, worst


@pytest.mark.parametrize("naming,units,up", [("ours", "m", "y"), ("cmu-motionbuilder", "cm", "y"),
                                             ("cmu-3dsmax", "m", "z")])
def test_rigid_estimate_read_back_within_1mm(gt_joints, tmp_path, naming, units, up):
    est = rigid_copy(gt_joints)
    sm = solve_skeleton(motion_from_positions(est, fps=6.0))
    out = tmp_path / "out.bvh"
    write_bvh(sm, out, naming=naming, units=units, up=up)
    names = {"ours": {n: n for n in est[0]}, "cmu-motionbuilder": MB, "cmu-3dsmax": MAX}[naming]
    mo, worst = _errors(out, est, names, units, up)
    assert len(worst) >= 14
    assert max(worst.values()) < 1e-3, worst
    assert mo.n_frames == 6 and mo.frame_time == pytest.approx(1 / 6.0, abs=1e-6)
    if naming != "ours":   # synth's retargeting recognises the CMU names
        assert detect_table(mo) == {"cmu-motionbuilder": "cmu_mb", "cmu-3dsmax": "cmu_3dsmax"}[naming]


def test_ground_truth_joints_on_rigid_bones_within_1mm(gt_joints, tmp_path):
    """The rig's own joints: bones that are one rig bone are rigid and come back within
    1 mm; the others (spine, collar, toes, fingers) move by their length change only."""
    sm = solve_skeleton(motion_from_positions(gt_joints, fps=6.0))
    write_bvh(sm, tmp_path / "gt.bvh")
    _, worst = _errors(tmp_path / "gt.bvh", gt_joints, {n: n for n in gt_joints[0]}, "m", "y")
    for joint in ("pelvis", "hip_l", "hip_r", "knee_l", "knee_r", "ankle_l", "ankle_r"):
        assert worst[joint] < 1e-3, (joint, worst[joint])
    # upper body: the error is the spine/collar length change, a few millimetres
    assert max(worst.values()) < 0.02, worst


def test_rigid_bones_named_in_the_fixture_are_rigid(gt_joints):
    for a, b in RIGID:
        for side in ("_l", "_r"):
            na = a if a in ("pelvis", "neck") else a + side
            nb = b if b == "head_top" else b + side
            d = [np.linalg.norm(j[na] - j[nb]) for j in gt_joints]
            assert np.ptp(d) < 1e-6, (na, nb)


def test_failed_frame_is_interpolated_and_listed(gt_joints, tmp_path):
    est = rigid_copy(gt_joints)
    holes = list(est)
    holes[2] = None                                   # a failed frame
    holes[4] = {k: v for k, v in est[4].items() if k != "elbow_l"}   # an incomplete one
    sm = solve_skeleton(motion_from_positions(holes, fps=6.0, frames=range(10, 16)))
    side = write_bvh(sm, tmp_path / "gap.bvh")
    text = side.read_text()
    assert "gaps: 2 rows" in text
    assert "\n12\tno estimate" in text and "\n14\tinterpolated: elbow_l" in text
    mo = read_bvh(tmp_path / "gap.bvh")
    assert mo.n_frames == 6
    # the pelvis of the failed frame lies between its neighbours; the other frames are exact
    pos = {r: own_fk(mo, r) for r in range(6)}
    mid = _to_world(pos[2]["pelvis"], "m", "y")
    assert np.linalg.norm(mid - (est[1]["pelvis"] + est[3]["pelvis"]) / 2) < 1e-6
    for r in (0, 1, 3, 5):
        assert np.linalg.norm(_to_world(pos[r]["hand_l"], "m", "y") - est[r]["hand_l"]) < 1e-3
    # the elbow of row 4 is interpolated, its shoulder still exact
    assert np.linalg.norm(_to_world(pos[4]["shoulder_l"], "m", "y") - est[4]["shoulder_l"]) < 1e-3
    assert "#" not in (tmp_path / "gap.bvh").read_text()   # BVH has no comments


def test_a_b_limbs_export_as_left_right_with_a_note(gt_joints, tmp_path):
    ab = [{k.replace("_l", "_a").replace("_r", "_b"): v for k, v in j.items()} for j in rigid_copy(gt_joints)]
    m = motion_from_positions(ab, fps=6.0)
    assert not m.sides_known and "hand_l" in m.names
    side = write_bvh(solve_skeleton(m), tmp_path / "ab.bvh")
    assert "sides: UNKNOWN" in side.read_text()
    assert "elbow_l" in read_bvh(tmp_path / "ab.bvh").joints


def test_blender_default_import_axes_give_world_axes(gt_joints, tmp_path):
    """docs/tutorial.md: Blender's BVH import defaults (Forward -Z, Up Y, scale 1) on a
    `--units m --up y` file give world axes: up +Z, the person facing -Y, left +X."""
    est = rigid_copy(gt_joints)
    write_bvh(solve_skeleton(motion_from_positions(est, fps=6.0)), tmp_path / "b.bvh")
    mo = read_bvh(tmp_path / "b.bvh")
    # Blender's axis_conversion(from_forward="-Z", from_up="Y") to its own (+Y forward, +Z up)
    to_blender = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])
    for r in range(mo.n_frames):
        p = {n: to_blender @ v for n, v in own_fk(mo, r).items()}
        assert np.linalg.norm(p["head_top"] - est[r]["head_top"]) < 1e-3
        assert p["head_top"][2] > p["pelvis"][2] + 0.4
    # rest pose (all channels zero): a T-pose standing up, facing -Y, left arm along +X
    rest = {n: to_blender @ (mo.offsets[mo.joint_index(n)]) for n in ("hip_l", "knee_l", "elbow_l", "foot_l")}
    assert rest["knee_l"][2] < -0.3 and rest["elbow_l"][0] > 0.2 and rest["foot_l"][1] < -0.1


def test_fitted_body_lengths_are_the_hierarchy(gt_joints, tmp_path):
    """A result's body record sets the offsets; the estimate's own lengths are not used."""
    body = {"thigh": 0.5, "shin": 0.4, "upper_arm": 0.3, "pelvis_width": 0.3, "pelvis_drop": 0.04}
    sm = solve_skeleton(motion_from_positions(gt_joints, fps=6.0), body=body)
    write_bvh(sm, tmp_path / "b.bvh", units="cm")
    mo = read_bvh(tmp_path / "b.bvh")
    length = {n: np.linalg.norm(mo.offsets[mo.joint_index(n)]) / 100 for n in mo.joints}
    assert length["knee_l"] == pytest.approx(0.5) and length["ankle_r"] == pytest.approx(0.4)
    assert length["elbow_l"] == pytest.approx(0.3) and length["hip_r"] == pytest.approx(np.hypot(0.15, 0.04))
    rigid = np.linalg.norm(gt_joints[0]["elbow_l"] - gt_joints[0]["wrist_l"])
    assert length["wrist_l"] == pytest.approx(rigid, abs=1e-6)   # not in the record: the median


def test_bent_elbows_and_knees_bend_as_hinges(gt_joints):
    """With the upper bone twisted to the bend plane, the lower bone's local rotation is
    a turn about the hinge axis only (z for the elbow, x for the knee, rest frame)."""
    sm = solve_skeleton(motion_from_positions(rigid_copy(gt_joints), fps=6.0))
    sk = sm.skeleton
    for joint, axis in (("elbow_l", 2), ("elbow_r", 2), ("knee_l", 0), ("knee_r", 0)):
        rv = Rotation.from_matrix(sm.rotations[:, sk.index(joint)]).as_rotvec()
        bent = np.linalg.norm(rv, axis=1) > np.radians(35)   # fully twisted beyond 30 deg
        if bent.any():
            off_axis = np.delete(rv[bent], axis, axis=1)
            assert np.abs(off_axis).max() < 1e-6, (joint, np.degrees(rv[bent]))
    assert any((np.linalg.norm(Rotation.from_matrix(sm.rotations[:, sk.index(j)]).as_rotvec(), axis=1)
                > np.radians(35)).any() for j in ("elbow_l", "elbow_r", "knee_l", "knee_r"))

"""BVH reading (analytic chains, malformed files), and retargeting onto the rig:
bone world directions match the motion's forward kinematics."""

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from synth.bvh import Motion, parse_frame_range, read_bvh, write_bvh
from synth.poses import load_library
from synth.retarget import (BVH_TO_WORLD, CMU_UNITS_TO_M, GIRDLE_BONES, bvh_directions, detect_table, retarget,
                            rotations_from_directions)
from synth.skinning import pose_body

CMU = Path(__file__).resolve().parents[2] / "synth" / "motion" / "131_01.bvh"

CHAIN = """HIERARCHY
ROOT root
{
  OFFSET 1 2 3
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT mid
  {
    OFFSET 0 2 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 0 1 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.04
0 0 0 0 0 0 0 0 0
10 0 0 90 0 0 0 0 90
"""


@pytest.fixture(scope="module")
def cmu():
    return read_bvh(CMU)


def test_analytic_chain(tmp_path):
    path = tmp_path / "chain.bvh"
    path.write_text(CHAIN)
    m = read_bvh(path)
    assert m.joints == ("root", "mid", "mid_End")
    assert m.parents == (-1, 0, 1)
    assert m.end_site == (False, False, True)
    assert m.channels[1] == ("Xrotation", "Yrotation", "Zrotation")
    assert m.frames.shape == (2, 9) and m.frame_time == 0.04
    p, _ = m.fk(0)
    np.testing.assert_allclose(p, [[1, 2, 3], [1, 4, 3], [1, 5, 3]], atol=1e-12)
    # frame 1: root moved +10 in x and turned 90 deg about Z (+Y -> -X); mid turns 90 about Z
    p, r = m.fk(1)
    np.testing.assert_allclose(p[0], [11, 2, 3], atol=1e-12)
    np.testing.assert_allclose(p[1], [11 - 2, 2, 3], atol=1e-12)
    np.testing.assert_allclose(p[2], [11 - 2, 2 - 1, 3], atol=1e-12)
    np.testing.assert_allclose(r[2], r[1])


def test_channel_order_is_respected(tmp_path):
    """'Zrotation Xrotation Yrotation' composes Rz @ Rx @ Ry (intrinsic)."""
    text = CHAIN.replace("10 0 0 90 0 0 0 0 90", "0 0 0 30 40 50 0 0 0")
    path = tmp_path / "order.bvh"
    path.write_text(text)
    _, r = read_bvh(path).fk(1)
    z, x, y = (Rotation.from_euler(a, d, degrees=True).as_matrix() for a, d in (("z", 30), ("x", 40), ("y", 50)))
    np.testing.assert_allclose(r[0], z @ x @ y, atol=1e-12)


def test_cmu_file(cmu):
    assert cmu.n_frames == 994 and cmu.frames.shape == (994, 96)
    assert cmu.frame_time == pytest.approx(1 / 120, rel=1e-3)
    assert len(cmu.joints) == 31 + 7  # 31 joints and 7 end sites
    cols = cmu.channel_columns()
    p, _ = cmu.fk(100)
    np.testing.assert_allclose(p[0], cmu.frames[100, cols[0][:3]])
    # segments are rigid: every joint's distance to its parent is its offset length
    for f in (0, 400, 993):
        p, _ = cmu.fk(f)
        for j, par in enumerate(cmu.parents):
            if par >= 0:
                assert np.linalg.norm(p[j] - p[par]) == pytest.approx(np.linalg.norm(cmu.offsets[j]), abs=1e-9)


@pytest.mark.parametrize("text,line,match", [
    (CHAIN.replace("CHANNELS 3 Xrotation", "CHANNELS x Xrotation"), 9, "count"),
    (CHAIN.replace("OFFSET 0 2 0", "OFFSET 0 two 0"), 8, "number"),
    (CHAIN.replace("Yrotation Zrotation\n", "Yrotation Wrotation\n"), 9, "Wrotation"),
    (CHAIN.replace("Frames: 2", "Frames: 3"), None, "Frames: 3"),
    (CHAIN.replace("0 0 0 0 0 0 0 0 0", "0 0 0 0 0 0 0 0"), 19, "expected 9"),
    (CHAIN.replace("HIERARCHY", "HIERARCHIE"), 1, "HIERARCHY"),
    (CHAIN[:60], None, "end of file"),
])
def test_malformed_files_name_file_and_line(tmp_path, text, line, match):
    path = tmp_path / "bad.bvh"
    path.write_text(text)
    with pytest.raises(ValueError, match=match) as exc:
        read_bvh(path)
    assert str(exc.value).startswith(f"{path}:")
    if line is not None:
        assert str(exc.value).startswith(f"{path}:{line}:")


def test_missing_file(tmp_path):
    with pytest.raises(ValueError, match="cannot read"):
        read_bvh(tmp_path / "none.bvh")


def test_write_read_roundtrip(tmp_path, cmu):
    path = tmp_path / "copy.bvh"
    write_bvh(cmu, path)
    m = read_bvh(path)
    assert m.joints == cmu.joints and m.channels == cmu.channels
    np.testing.assert_allclose(m.frames, cmu.frames, atol=1e-6)
    np.testing.assert_allclose(m.fk(500)[0], cmu.fk(500)[0], atol=1e-4)


def test_parse_frame_range():
    assert parse_frame_range(None, 10) == range(10)
    assert list(parse_frame_range("2:8:3", 10)) == [2, 5]
    assert list(parse_frame_range("::4", 10)) == [0, 4, 8]
    assert list(parse_frame_range("7:", 10)) == [7, 8, 9]
    assert list(parse_frame_range("3", 10)) == [3]
    for bad in ("a:b", "1:2:0", "1:2:3:4", "12"):
        with pytest.raises(ValueError, match="frames"):
            parse_frame_range(bad, 10)


def _angles(body, posed, dirs):
    out = {}
    for bone, v in dirs.items():
        i = body.bone_index(bone)
        u = posed.bone_tails[i] - posed.bone_heads[i]
        out[bone] = np.degrees(np.arccos(np.clip(u @ v / np.linalg.norm(u), -1, 1)))
    return out


def _rest_joints(body):
    return pose_body(body, {}, floor=False).joints()


def test_retarget_cmu_directions_within_3_degrees(cmu, body):
    assert detect_table(cmu) == "cmu_3dsmax"
    n_bones = 0
    for f in range(0, cmu.n_frames, 20):
        rot, t = retarget(cmu, body, f)                 # floor="frame"
        posed = pose_body(body, rot, root_translation=t)
        dirs = {k: v for k, v in bvh_directions(cmu, f).items() if k not in GIRDLE_BONES}
        ang = _angles(body, posed, dirs)
        assert max(ang.values()) < 3.0, (f, max(ang, key=ang.get))
        n_bones = max(n_bones, len(ang))
        # the girdles keep the rig's proportions (the motion's differ: hips 13 cm apart)
        j, rest = posed.joints(), _rest_joints(body)
        def gap(p, a, b):
            return np.linalg.norm(p[a] - p[b])
        assert gap(j, "hip_l", "hip_r") == pytest.approx(gap(rest, "hip_l", "hip_r"), abs=1e-6), f
        assert gap(j, "pelvis", "hip_l") == pytest.approx(gap(rest, "pelvis", "hip_l"), abs=1e-6), f
        # the collars turn with the motion's own collar joints, a little apart
        assert gap(j, "shoulder_l", "shoulder_r") == pytest.approx(gap(rest, "shoulder_l", "shoulder_r"), abs=0.005), f
        # root translation follows the motion in x, y (metres)
        hips = BVH_TO_WORLD @ cmu.fk(f)[0][0] * CMU_UNITS_TO_M
        np.testing.assert_allclose(posed.joints()["pelvis"][:2], hips[:2], atol=1e-9)
        assert posed.vertices[:, 2].min() == pytest.approx(0.0, abs=1e-9)
        # the pelvis turns with the motion: hip-to-hip axis matches
        p, _ = cmu.fk(f)
        lat = BVH_TO_WORLD @ (p[cmu.joint_index("LeftHip")] - p[cmu.joint_index("RightHip")])
        j = posed.joints()
        rig = j["hip_l"] - j["hip_r"]
        lat, rig = lat[:2] / np.linalg.norm(lat[:2]), rig[:2] / np.linalg.norm(rig[:2])
        assert np.degrees(np.arccos(np.clip(lat @ rig, -1, 1))) < 10
    assert n_bones >= 22


def _mb_motion_from_pose(body, rotations, root_t, root_rotation=None):
    """A BVH with MotionBuilder names whose FK reproduces the posed rig's joints."""
    posed = pose_body(body, rotations, root_translation=root_t, root_rotation=root_rotation, floor=False)
    c = BVH_TO_WORLD
    u = CMU_UNITS_TO_M
    names = [b.replace("HandFinger1", "HandIndex1") for b in body.bones]
    skin = posed.bone_matrices[:, :3, :3] @ np.transpose(body.rest_frames, (0, 2, 1))
    w_bvh = np.einsum("ij,bjk,kl->bil", c.T, skin, c)
    joints, parents, offsets, channels, ends, values = [], [], [], [], [], []
    index = {}
    has_child = {p for p in body.parents if p >= 0}
    for i, p in enumerate(body.parents):
        index[i] = len(joints)
        joints.append(names[i])
        parents.append(-1 if p < 0 else index[p])
        order = "ZXY" if i % 2 else "XYZ"
        chans = [f"{a}rotation" for a in order]
        if p < 0:
            off = c.T @ body.heads[i] / u
            offsets.append(off)
            chans = ["Xposition", "Yposition", "Zposition"] + chans
            local = w_bvh[i]
            values += list(c.T @ posed.bone_heads[i] / u - off)
        else:
            offsets.append(c.T @ (body.heads[i] - body.heads[p]) / u)
            local = w_bvh[p].T @ w_bvh[i]
        values += list(Rotation.from_matrix(local).as_euler(order, degrees=True))
        channels.append(tuple(chans))
        ends.append(False)
        if i not in has_child:
            joints.append(names[i] + "_End")
            parents.append(index[i])
            offsets.append(c.T @ (body.tails[i] - body.heads[i]) / u)
            channels.append(())
            ends.append(True)
    # end sites were appended right after their joint, so parents still come first
    return posed, Motion(tuple(joints), tuple(parents), np.array(offsets), tuple(channels), tuple(ends),
                         np.array([values]), 1 / 30, "synthetic-mb")


@pytest.mark.parametrize("pose_name", ["walk_l", "hands_on_head", "squat", "arms_crossed"])
def test_retarget_synthetic_motionbuilder_bvh(tmp_path, body, pose_name):
    pose = load_library()[pose_name]
    turn = Rotation.from_euler("zx", [70, 10], degrees=True)
    posed, motion = _mb_motion_from_pose(body, pose.rotations, np.array([0.4, -0.3, 0.0]), turn)
    path = tmp_path / "mb.bvh"
    write_bvh(motion, path)
    m = read_bvh(path)
    assert detect_table(m) == "cmu_mb"
    # the reader's FK reproduces the rig's posed joints
    p, _ = m.fk(0)
    for i, name in enumerate(body.bones):
        j = m.joint_index(name.replace("HandFinger1", "HandIndex1"))
        np.testing.assert_allclose(BVH_TO_WORLD @ p[j] * CMU_UNITS_TO_M, posed.bone_heads[i], atol=1e-4)
    rot, t = retarget(m, body, 0, floor="none")   # same skeleton: the motion's height is exact
    again = pose_body(body, rot, root_translation=t)
    dirs = bvh_directions(m, 0)
    assert len(dirs) >= 28
    ang = _angles(body, again, dirs)
    assert max(ang.values()) < 3.0
    # and the joints land where the original pose put them (up to twist, which moves no joint)
    ja, jb = again.joints(), posed.joints()
    for k in ("elbow_l", "wrist_r", "knee_l", "ankle_r", "head_top", "shoulder_l"):
        assert np.linalg.norm(ja[k] - jb[k]) < 0.03, k


def test_retarget_floor_modes(cmu, body):
    frames = range(0, cmu.n_frames, 3)
    lows = {}
    for mode in ("frame", "clip", "none"):
        lows[mode] = []
        for f in frames:
            rot, t = retarget(cmu, body, f, floor=mode)
            lows[mode].append(pose_body(body, rot, root_translation=t).vertices[:, 2].min())
    np.testing.assert_allclose(lows["frame"], 0.0, atol=1e-9)
    # one offset for the clip: never below the floor, touching it somewhere
    assert min(lows["clip"]) > -1e-9 and min(lows["clip"]) < 0.01
    shift = np.array(lows["clip"]) - np.array(lows["none"])
    np.testing.assert_allclose(shift, shift[0], atol=1e-9)
    with pytest.raises(ValueError, match="floor"):
        retarget(cmu, body, 0, floor="ground")


def test_rotations_from_directions(body):
    dirs = {"LeftArm": (1, 0, 0), "LeftForeArm": (0, -1, 0), "RightUpLeg": (0, -1, -1)}
    rot = rotations_from_directions(body, dirs)
    posed = pose_body(body, rot, floor=False)
    ang = _angles(body, posed, {k: np.asarray(v, float) / np.linalg.norm(v) for k, v in dirs.items()})
    assert max(ang.values()) < 1e-6
    with pytest.raises(ValueError, match="Nope"):
        rotations_from_directions(body, {"Nope": (1, 0, 0)})


def test_unknown_naming(tmp_path):
    path = tmp_path / "chain.bvh"
    path.write_text(CHAIN)
    with pytest.raises(ValueError, match="no retargeting table"):
        detect_table(read_bvh(path))

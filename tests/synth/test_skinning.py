"""Ground-truth tests of synth.skinning: FK semantics, LBS against a brute-force loop."""

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from synth.body import PART_NAMES
from synth.skinning import JOINT_BONES, pose_body

ASSETS = Path(__file__).resolve().parents[2] / "synth" / "assets"


def _descendants(body, name):
    out = {body.bone_index(name)}
    for i, p in enumerate(body.parents):
        if p in out:
            out.add(i)
    return out


def _reference_pose(body, rotations, root_t=np.zeros(3)):
    """Brute force: recursive FK with 4x4 matrices and a per-vertex loop."""
    def rest(i):
        m = np.eye(4)
        m[:3, :3] = body.rest_frames[i]
        m[:3, 3] = body.heads[i]
        return m

    def local(i):
        m = np.eye(4)
        e = rotations.get(body.bones[i], (0, 0, 0))
        m[:3, :3] = Rotation.from_euler("xyz", e).as_matrix()
        return m

    def world(i):
        p = body.parents[i]
        if p < 0:
            t = np.eye(4)
            t[:3, 3] = root_t
            return t @ rest(i) @ local(i)
        return world(p) @ np.linalg.inv(rest(p)) @ rest(i) @ local(i)

    skin = [world(i) @ np.linalg.inv(rest(i)) for i in range(len(body.bones))]
    idx = np.random.default_rng(0).choice(len(body.vertices), 300, replace=False)
    out = []
    for v in idx:
        acc = np.zeros(4)
        for b, w in zip(body.weight_indices[v], body.weight_values[v]):
            acc += w * (skin[b] @ np.append(body.vertices[v], 1.0))
        out.append(acc[:3])
    return idx, np.array(out), np.array([world(i)[:3, 3] for i in range(len(body.bones))])


def test_rest_pose_reproduces_rest_mesh(body):
    p = pose_body(body, {})
    np.testing.assert_allclose(p.vertices, body.vertices, atol=1e-12)
    np.testing.assert_allclose(p.bone_heads, body.heads, atol=1e-12)
    np.testing.assert_allclose(p.bone_tails, body.tails, atol=1e-12)
    for name, (pos, _) in body.landmarks.items():
        np.testing.assert_allclose(p.landmarks[name], pos, atol=1e-12)
    assert p.faces is body.faces


def test_matches_brute_force_reference(body):
    rng = np.random.default_rng(7)
    rot = {b: rng.uniform(-0.6, 0.6, 3) for b in body.bones if b != "Hips"}
    t = np.array([0.3, -0.2, 0.1])
    p = pose_body(body, rot, root_translation=t)
    idx, ref, heads = _reference_pose(body, rot, t)
    np.testing.assert_allclose(p.vertices[idx], ref, atol=1e-10)
    np.testing.assert_allclose(p.bone_heads, heads, atol=1e-10)


def test_one_bone_moves_only_its_vertices(body):
    p = pose_body(body, {"LeftForeArm": (0.8, 0.2, -0.3)}, floor=False)
    moved = np.linalg.norm(p.vertices - body.vertices, axis=1) > 1e-12
    affected = list(_descendants(body, "LeftForeArm"))
    weighted = body.weights[:, affected].sum(axis=1) > 0
    assert moved.any()
    assert not np.any(moved & ~weighted)
    assert np.all(moved[body.weights[:, affected].sum(axis=1) > 0.01])


def test_joints_follow_bones(body):
    rest = pose_body(body, {}).joints()
    p = pose_body(body, {"LeftForeArm": (1.0, 0.0, 0.0)}, floor=False)
    j = p.joints()
    assert set(j) == set(JOINT_BONES)
    for name in ("elbow_l", "shoulder_l", "wrist_r", "pelvis", "head_top", "knee_l", "foot_r"):
        np.testing.assert_allclose(j[name], rest[name], atol=1e-12)
    # the wrist and fingertip rotate rigidly about the elbow
    for name in ("wrist_l", "hand_l"):
        assert np.linalg.norm(j[name] - j["elbow_l"]) == pytest.approx(
            np.linalg.norm(rest[name] - rest["elbow_l"]), abs=1e-9)
        assert np.linalg.norm(j[name] - rest[name]) > 0.05
    # bone lengths are preserved in any pose
    q = pose_body(body, {"LeftArm": (0.3, 0.5, 1.0), "RightUpLeg": (-1.0, 0, 0.2)})
    np.testing.assert_allclose(np.linalg.norm(q.bone_tails - q.bone_heads, axis=1), body.bone_lengths, atol=1e-12)


def test_blender_euler_semantics_with_makehuman_t_pose(body):
    """The MPFB2 example T pose (Blender XYZ Euler) makes the arms horizontal."""
    src = Path("/work/shared/assets/makehuman/t-pose.cmu_mb.json")
    if src.exists():
        rot = json.loads(src.read_text())["bone_rotations"]
    else:  # the same values, for users without ../shared
        rot = {"LeftArm": [0, 0, 0.43633], "RightArm": [0, 0, -0.43633], "LeftForeArm": [-0.61087, 0, 0],
               "RightForeArm": [-0.61087, 0, 0], "LeftShoulder": [0, 0, 0.36652], "RightShoulder": [0, 0, -0.36652]}
    p = pose_body(body, rot)
    j = p.joints()
    for s, sign in (("l", 1), ("r", -1)):
        arm = j[f"wrist_{s}"] - j[f"shoulder_{s}"]
        arm /= np.linalg.norm(arm)
        assert sign * arm[0] > 0.97          # pointing sideways, nearly horizontal
    # passing the same triples to from_euler('zyx') instead moves the hands far away
    wrong = {k: Rotation.from_euler("zyx", v).as_euler("xyz") for k, v in rot.items()}
    q = pose_body(body, wrong).joints()
    assert np.linalg.norm(q["hand_l"] - j["hand_l"]) > 0.3


def test_left_arm_z_raises_left_arm(body):
    p = pose_body(body, {"LeftArm": (0, 0, 1.0)}, floor=False)
    assert p.joints()["wrist_l"][2] > body.heads[body.bone_index("LeftHand"), 2] + 0.2


def test_root_translation_rotation_and_floor(body):
    t = np.array([0.5, -1.0, 0.2])
    p = pose_body(body, {}, root_translation=t)
    np.testing.assert_allclose(p.vertices, body.vertices + t, atol=1e-12)
    r = Rotation.from_euler("z", 90, degrees=True)
    q = pose_body(body, {}, root_rotation=r, floor=False)
    hips = body.heads[body.bone_index("Hips")]
    np.testing.assert_allclose(q.vertices, (body.vertices - hips) @ r.as_matrix().T + hips, atol=1e-12)
    np.testing.assert_allclose(q.bone_heads[body.bone_index("Hips")], hips, atol=1e-12)
    # default floor: lowest vertex on z = 0 in a squat-like pose
    s = pose_body(body, {"LeftUpLeg": (-1.2, 0, 0), "RightUpLeg": (-1.2, 0, 0),
                         "LeftLeg": (1.8, 0, 0), "RightLeg": (1.8, 0, 0)})
    assert s.vertices[:, 2].min() == pytest.approx(0.0, abs=1e-12)
    assert s.joints()["pelvis"][2] < body.heads[body.bone_index("Hips"), 2] - 0.1
    f = pose_body(body, {}, root_translation=t, floor=True)
    assert f.vertices[:, 2].min() == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(f.vertices[:, :2], body.vertices[:, :2] + t[:2], atol=1e-12)


def test_posed_mesh_stays_closed(body):
    p = pose_body(body, {"LeftArm": (0.4, 0.2, 0.9), "LeftForeArm": (1.2, 0, 0), "Head": (0.3, 0, 0.2)})
    m = trimesh.Trimesh(p.vertices, p.faces, process=False)
    assert m.is_watertight and m.euler_number == 2


def test_bad_rotations(body):
    with pytest.raises(ValueError, match="LeftArmm"):
        pose_body(body, {"LeftArmm": (0, 0, 0)})
    with pytest.raises(ValueError, match="LeftArm"):
        pose_body(body, {"LeftArm": (0, 0)})
    with pytest.raises(ValueError, match="root_rotation"):
        pose_body(body, {}, root_rotation=np.eye(2))


def test_head_top_is_the_crown_of_the_skin(body):
    """head_top is the head's skin point farthest along the Head bone, in any head pose."""
    head = PART_NAMES.index("head")
    for rot in ({}, {"Head": (0.6, 0.0, 0.0)}, {"Head": (0.0, 0.0, -0.5), "Neck": (-0.3, 0, 0)}):
        p = pose_body(body, rot)
        j = p.joints()
        i = p.bones.index("Head")
        axis = p.bone_tails[i] - p.bone_heads[i]
        skin = p.vertices[p.vertex_part == head]
        assert j["head_top"] @ axis == pytest.approx((skin @ axis).max(), abs=1e-12)
        assert any(np.array_equal(j["head_top"], v) for v in skin)   # a skin vertex
        # on the skull: a few cm from the bone's tail, never the tail itself
        assert 0.005 < np.linalg.norm(j["head_top"] - p.bone_tails[i]) < 0.05
    rest = pose_body(body, {}).joints()["head_top"]
    top = pose_body(body, {}).vertices[:, 2].max()
    assert rest[2] == pytest.approx(top, abs=0.005)     # upright: the top of the head

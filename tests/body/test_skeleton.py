"""volcap.body.skeleton: the kinematic tree, BodyDims / body.yaml, forward kinematics, limits,
quaternions (scipy's Rotation as the oracle)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from volcap.body.skeleton import (
    DOF,
    JOINTS,
    PARENT,
    TRUNK_SECTION_RATIOS,
    BodyDims,
    Pose,
    capsules,
    clamp_pose,
    forward_kinematics,
    matrix_to_quaternion,
    quaternion_to_matrix,
    read_body,
    rest_offsets,
    rest_pose,
    rotation_about,
    section_excess,
    write_body,
)
from volcap.errors import VolcapError

J = {n: i for i, n in enumerate(JOINTS)}


def test_tree_has_the_20_ground_truth_joints_parents_first():
    assert len(JOINTS) == 20 and PARENT[0] == -1
    assert all(0 <= PARENT[j] < j for j in range(1, 20))
    assert {"wrist_l", "ankle_r", "head_top", "foot_l", "hand_r"} <= set(JOINTS)


def test_rest_pose_bone_lengths_are_the_dims():
    d = BodyDims().scaled(1.1)
    pos, W = forward_kinematics(rest_pose((0, 0, 1.0)), rest_offsets(d))
    b = d.bones()
    assert np.linalg.norm(pos[J["knee_l"]] - pos[J["hip_l"]]) == pytest.approx(b["thigh"])
    assert np.linalg.norm(pos[J["hand_r"]] - pos[J["wrist_r"]]) == pytest.approx(b["hand"])
    assert np.linalg.norm(pos[J["hip_l"]] - pos[J["hip_r"]]) == pytest.approx(b["pelvis_width"])
    # the person's left is +x and the feet point forward (-y) in the body frame
    assert pos[J["hip_l"], 0] > 0 > pos[J["hip_r"], 0]
    assert pos[J["foot_l"], 1] < pos[J["ankle_l"], 1]
    assert np.allclose(W, np.eye(3))


def test_a_rotation_moves_only_the_subtree():
    off = rest_offsets(BodyDims())
    p0 = rest_pose((0, 0, 1.0))
    rot = p0.rotations.copy()
    rot[J["ankle_l"]] = rotation_about((1, 0, 0), np.radians(90))  # left knee bent 90 degrees
    pos0, _ = forward_kinematics(p0, off)
    pos1, _ = forward_kinematics(Pose(p0.root_m, rot), off)
    moved = {JOINTS[j] for j in range(20) if not np.allclose(pos0[j], pos1[j])}
    assert moved == {"ankle_l", "foot_l"}
    # the knee bends backwards: the ankle goes behind the knee (+y = back)
    assert pos1[J["ankle_l"], 1] - pos1[J["knee_l"], 1] == pytest.approx(BodyDims().shin)


def test_clamp_pose_keeps_hinges_in_range_and_limits_twist():
    p = rest_pose()
    rot = p.rotations.copy()
    rot[J["ankle_l"]] = rotation_about((1, 0, 0), np.radians(-40))  # knee bent forward: impossible
    rot[J["wrist_r"]] = rotation_about((0, 1, 0), 0.5)  # elbow about a locked axis
    rot[J["knee_r"]] = rotation_about((0, 0, 1), np.radians(120))  # thigh twisted 120 degrees
    rot[J["hip_l"]] = rotation_about((0, 1, 0), 0.3)  # no degree of freedom
    c = clamp_pose(Pose(p.root_m, rot)).rotations
    assert np.allclose(c[J["ankle_l"]], np.eye(3))
    assert np.allclose(c[J["wrist_r"]], np.eye(3))
    assert np.allclose(c[J["hip_l"]], np.eye(3))
    twist = np.degrees(np.arctan2(c[J["knee_r"]][1, 0], c[J["knee_r"]][0, 0]))
    lim = next(d.twist_limit_deg for d in DOF if d.joint == J["knee_r"])
    assert twist == pytest.approx(lim, abs=0.5)


def test_end_capsules_stop_one_radius_before_the_extremity():
    d = BodyDims()
    pos, _ = forward_kinematics(rest_pose((0, 0, 1.0)), rest_offsets(d))
    a, b = capsules(pos, d.radii())
    hand = J["hand_l"] - 1
    assert np.linalg.norm(pos[J["hand_l"]] - b[hand]) == pytest.approx(d.r_hand)
    assert np.allclose(b[J["knee_l"] - 1], pos[J["knee_l"]])


def test_body_yaml_round_trip_and_errors(tmp_path):
    d = BodyDims().scaled(0.93, 1.2, provenance="test")
    write_body(tmp_path / "body.yaml", d)
    back = read_body(tmp_path / "body.yaml")
    assert back.bones() == pytest.approx(d.bones(), abs=1e-5) and back.provenance == "test"
    (tmp_path / "bad.yaml").write_text("format: volcap-body\nbones_m: {thigh: 0.4}\nradii_m: {}\n")
    with pytest.raises(VolcapError, match=r"bad.yaml: bones_m.pelvis_width: missing"):
        read_body(tmp_path / "bad.yaml")
    (tmp_path / "neg.yaml").write_text((tmp_path / "body.yaml").read_text().replace(
        "thigh: 0.3", "thigh: -0.3"))
    with pytest.raises(VolcapError, match=r"neg.yaml: .*thigh"):
        read_body(tmp_path / "neg.yaml")
    (tmp_path / "other.yaml").write_text("a: 1\n")
    with pytest.raises(VolcapError, match="not a body file"):
        read_body(tmp_path / "other.yaml")


def test_the_trunk_has_a_flat_section_and_old_body_files_get_the_reference_one(tmp_path):
    d = BodyDims().scaled(1.0, 1.2)
    sec = d.sections()
    r = d.radii()
    assert np.array_equal(sec[J["chest"]], [d.r_spine, d.r_spine_depth, d.r_spine_front])
    others = [j for j in range(1, len(JOINTS)) if j != J["chest"]]
    assert np.array_equal(sec[others, 0], r[others]) and np.array_equal(sec[others, 1], r[others])
    assert not sec[others, 2].any()
    assert d.r_spine_depth < d.r_spine  # the trunk is shallower than it is wide
    # a body.yaml written before the section existed: the reference shape of its r_spine
    write_body(tmp_path / "body.yaml", d)
    text = "".join(line for line in (tmp_path / "body.yaml").read_text().splitlines(True)
                   if "r_spine_depth" not in line and "r_spine_front" not in line)
    (tmp_path / "old.yaml").write_text(text)
    old = read_body(tmp_path / "old.yaml")
    assert old.r_spine == pytest.approx(d.r_spine)
    assert old.r_spine_depth == pytest.approx(TRUNK_SECTION_RATIOS["r_spine_depth"] * d.r_spine)
    assert old.r_spine_front == pytest.approx(TRUNK_SECTION_RATIOS["r_spine_front"] * d.r_spine)


def test_section_excess_is_the_round_capsule_distance_and_its_gradient():
    rng = np.random.default_rng(5)
    R = Rotation.random(random_state=6).as_matrix()
    a, b = np.zeros(3), 0.5 * R[:, 2]
    x = rng.normal(size=(200, 3)) * 0.2
    e, g = section_excess(x, a, b, R, (0.1, 0.1, 0.0))
    t = np.clip(x @ b / (b @ b), 0, 1)
    np.testing.assert_allclose(e, np.linalg.norm(x - t[:, None] * b, axis=1) - 0.1, atol=1e-12)
    sec = (0.15, 0.09, 0.013)
    e, g = section_excess(x, a, b, R, sec)
    h = 1e-6
    num = np.stack([(section_excess(x + h * np.eye(3)[k], a, b, R, sec)[0]
                     - section_excess(x - h * np.eye(3)[k], a, b, R, sec)[0]) / (2 * h)
                    for k in range(3)], axis=1)
    np.testing.assert_allclose(g, num, atol=1e-7)
    # points on the ellipse around the middle of the axis are on the surface; one in front
    # of the belly at the round capsule's radius is outside, one at the side is inside
    th = np.linspace(0, 2 * np.pi, 9)
    ring = (np.outer(0.15 * np.cos(th), R[:, 0]) + np.outer(0.09 * np.sin(th) - 0.013, R[:, 1])
            + 0.25 * R[:, 2])
    np.testing.assert_allclose(section_excess(ring, a, b, R, sec)[0], 0.0, atol=1e-12)
    front, side = 0.25 * R[:, 2] - 0.14 * R[:, 1], 0.25 * R[:, 2] + 0.14 * R[:, 0]
    ex = section_excess(np.array([front, side]), a, b, R, sec)[0]
    assert ex[0] > 0.02 and ex[1] < 0


def test_quaternions_agree_with_scipy():
    rng = np.random.default_rng(3)
    R = Rotation.random(500, random_state=4).as_matrix()
    # the branches of Shepperd's method: near the identity, half turns about each axis
    R = np.concatenate([R, np.eye(3)[None], np.diag([1.0, -1, -1])[None],
                        np.diag([-1.0, 1, -1])[None], np.diag([-1.0, -1, 1])[None]])
    q = matrix_to_quaternion(R)
    ref = Rotation.from_matrix(R).as_quat()  # x, y, z, w
    np.testing.assert_allclose(q, np.concatenate([ref[:, 3:], ref[:, :3]], axis=1), atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(quaternion_to_matrix(q), R, atol=1e-12)
    wxyz = rng.normal(size=(50, 4))
    xyzw = np.concatenate([wxyz[:, 1:], wxyz[:, :1]], axis=1)
    np.testing.assert_allclose(quaternion_to_matrix(wxyz), Rotation.from_quat(xyzw).as_matrix(),
                               atol=1e-12)

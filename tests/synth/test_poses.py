"""The pose library: topology coverage, contacts at 2 cm on the skinned mesh, YAML errors,
random poses."""

import numpy as np
import pytest
import yaml

from synth.poses import (JOINT_LIMITS, LIBRARY_PATH, TOPOLOGIES, Pose, load_library, part_distance,
                         random_pose)
from synth.skinning import pose_body

LIBRARY = load_library()
TOUCH_M, APART_M = 0.01, 0.04


def test_library_size_and_topologies():
    assert len(LIBRARY) >= 24
    assert all(isinstance(p, Pose) for p in LIBRARY.values())
    assert {p.topology for p in LIBRARY.values()} == set(TOPOLOGIES)
    for name in ("t_pose", "a_pose", "walk_l", "arms_raised", "arms_forward", "knee_raised_l", "squat"):
        assert LIBRARY[name].topology == "free"
    for p in LIBRARY.values():
        assert p.description
        # every pose except the reference ones states what it checks
        assert p.touch or p.apart
        if p.topology != "free":
            assert p.touch, p.name


@pytest.mark.parametrize("name", list(LIBRARY))
def test_pose_contacts_at_2cm(body, name):
    """Parts that should merge at 2 cm touch (< 1 cm); parts that should stay separate
    branches are > 4 cm apart."""
    pose = LIBRARY[name]
    posed = pose_body(body, pose.rotations)
    for a, b in pose.touch:
        d = part_distance(posed, a, b)
        assert d < TOUCH_M, f"{name}: {a} and {b} are {d * 100:.1f} cm apart, should touch"
    for a, b in pose.apart:
        d = part_distance(posed, a, b)
        assert d > APART_M, f"{name}: {a} and {b} are only {d * 100:.1f} cm apart"


def test_part_distance_ground_truth(body):
    """Rest pose: distance between the feet is at most the brute-force vertex distance
    (and within a triangle size of it); adjacent parts meet only along their border."""
    rest = pose_body(body, {})
    feet = body.vertices[body.part_mask("foot_l")], body.vertices[body.part_mask("foot_r")]
    brute = np.min(np.linalg.norm(feet[0][:, None] - feet[1][None], axis=2))
    d = part_distance(rest, "foot_l", "foot_r")
    assert d <= brute + 1e-12 and d > brute - 0.01
    assert part_distance(rest, "upper_arm_l", "torso") > 0.02
    # without the exclusion the shared border (one triangle row apart) reads as contact
    assert part_distance(rest, "upper_arm_l", "torso", exclude_boundary_m=0) < 0.015
    with pytest.raises(ValueError, match="share"):
        part_distance(rest, "arm_l", "hand_l")


def _write(tmp_path, data):
    path = tmp_path / "lib.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _good():
    return {"p1": {"topology": "free", "description": "x", "bones": {"LeftArm": [0, 0, 30]}}}


def test_yaml_roundtrip(tmp_path):
    lib = load_library(_write(tmp_path, _good()))
    np.testing.assert_allclose(lib["p1"].rotations["LeftArm"], [0, 0, np.radians(30)])
    assert lib["p1"].topology == "free"


@pytest.mark.parametrize("mutate,match", [
    (lambda d: d["p1"]["bones"].update({"LeftArmm": [0, 0, 0]}), r"p1.*bones.*LeftArmm"),
    (lambda d: d["p1"]["bones"].update({"LeftArm": [0, "a", 0]}), r"p1.*bones.*LeftArm"),
    (lambda d: d["p1"]["bones"].update({"LeftArm": [0, 0]}), r"p1.*bones.*LeftArm"),
    (lambda d: d["p1"]["bones"].update({"LeftArm": [0, 0, float("nan")]}), r"p1.*LeftArm"),
    (lambda d: d["p1"].update({"topology": "nope"}), r"p1.*topology.*nope"),
    (lambda d: d["p1"].update({"bonez": {}}), r"p1.*unknown key.*bonez"),
    (lambda d: d["p1"].update({"touch": [["hand_l", "knee"]]}), r"p1.*touch.*knee"),
    (lambda d: d.update({"p2": [1, 2]}), r"p2"),
])
def test_yaml_errors_name_file_pose_and_key(tmp_path, mutate, match):
    data = _good()
    mutate(data)
    path = _write(tmp_path, data)
    with pytest.raises(ValueError, match=match) as exc:
        load_library(path)
    assert str(path) in str(exc.value)


def test_yaml_syntax_error(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("p1: {topology: free, bones: [")
    with pytest.raises(ValueError, match="bad.yaml.*YAML"):
        load_library(path)


def test_library_file_is_the_default():
    assert load_library(LIBRARY_PATH).keys() == LIBRARY.keys()


def test_random_pose_deterministic_and_within_limits(body):
    a = random_pose(np.random.default_rng(5), name="random-5-0")
    b = random_pose(np.random.default_rng(5), name="random-5-0")
    c = random_pose(np.random.default_rng(6))
    assert a.name == "random-5-0"
    assert a.rotations.keys() == b.rotations.keys() == set(JOINT_LIMITS)
    for k in a.rotations:
        np.testing.assert_array_equal(a.rotations[k], b.rotations[k])
    assert any(not np.allclose(a.rotations[k], c.rotations[k]) for k in a.rotations)
    rng = np.random.default_rng(0)
    for _ in range(50):
        p = random_pose(rng)
        for bone, ang in p.rotations.items():
            lo, hi = np.radians(np.asarray(JOINT_LIMITS[bone], float).T)
            assert np.all(ang >= lo - 1e-12) and np.all(ang <= hi + 1e-12)
    posed = pose_body(body, a.rotations)
    assert posed.vertices[:, 2].min() == pytest.approx(0.0)
    assert set(JOINT_LIMITS) <= set(body.bones)


def test_random_pose_custom_limits():
    p = random_pose(np.random.default_rng(1), limits={"LeftArm": ((10, 10), (0, 0), (-5, -5))})
    np.testing.assert_allclose(np.degrees(p.rotations["LeftArm"]), [10, 0, -5])
    with pytest.raises(ValueError, match="LeftArm"):
        random_pose(np.random.default_rng(1), limits={"LeftArm": ((10, 0), (0, 0), (0, 0))})


def test_jitter_pose_is_seeded_bounded_and_keeps_the_intent():
    from synth.poses import JOINT_LIMITS, jitter_pose, load_library

    pose = load_library()["t_pose"]
    a = jitter_pose(pose, np.random.default_rng(5), sd_deg=8.0)
    b = jitter_pose(pose, np.random.default_rng(5), sd_deg=8.0)
    c = jitter_pose(pose, np.random.default_rng(6), sd_deg=8.0)
    assert a.topology == pose.topology
    assert all(np.array_equal(a.rotations[k], b.rotations[k]) for k in a.rotations)
    assert any(not np.allclose(a.rotations[k], c.rotations[k]) for k in a.rotations)
    for bone, lim in JOINT_LIMITS.items():
        lo, hi = np.radians(np.asarray(lim, float).T)
        base = np.asarray(pose.rotations.get(bone, np.zeros(3)), float)
        inside = (base >= lo) & (base <= hi)
        r = a.rotations[bone]
        assert np.all((r[inside] >= lo[inside] - 1e-12) & (r[inside] <= hi[inside] + 1e-12))
        # the noise is of the requested size: a few sd at most
        assert np.all(np.abs(np.degrees(r - base)) <= 8.0 * 6)
    zero = jitter_pose(pose, np.random.default_rng(1), sd_deg=0.0)
    for bone in JOINT_LIMITS:
        np.testing.assert_allclose(zero.rotations[bone], pose.rotations.get(bone, np.zeros(3)))


def test_mix_poses_takes_each_bone_group_from_its_pose():
    from synth.poses import ARM_BONES, LEG_BONES, load_library, mix_poses

    lib = load_library()
    upper, legs, left, right = lib["head_on_shoulder_l"], lib["walk_l"], lib["hands_on_head"], lib["t_pose"]
    m = mix_poses(upper, legs, left_arm=left, right_arm=right)
    assert m.topology == "" and m.name == "head_on_shoulder_l+walk_l+hands_on_head+t_pose"
    for bone in set(m.rotations) | set(upper.rotations) | set(legs.rotations):
        src = (legs if bone in LEG_BONES else left if bone in ARM_BONES["l"]
               else right if bone in ARM_BONES["r"] else upper)
        np.testing.assert_array_equal(m.rotations.get(bone, np.zeros(3)),
                                      src.rotations.get(bone, np.zeros(3)))
    # the head tilt is the upper pose's; nothing of the other poses' trunk leaks in
    assert "Neck" in m.rotations and not (LEG_BONES & set(upper.rotations) - set(legs.rotations))


def test_mix_pairs_and_arm_triples_cover_new_combinations_only():
    from synth.poses import (ARM_BONES, TWO_HANDED, _bones_key, _legs, arm_mix_triples,
                             load_library, mix_pairs)

    lib = load_library()
    pairs = mix_pairs(lib)
    assert pairs and all(_legs(lib[u]) != _legs(lib[lo]) for u, lo in pairs)
    assert len(set(pairs)) == len(pairs) and not any(u == "full" for u, _ in pairs)
    # every distinct leg posture appears, on the walk's upper body among others
    assert {_legs(lib[lo]) for _, lo in pairs} >= {_legs(lib[n]) for n in ("walk_l", "squat")}
    triples = arm_mix_triples(lib)
    assert len(set(triples)) == len(triples)
    assert not any(set(t) & set(TWO_HANDED) for t in triples)
    # one hand on the head while the other hangs: not in the library, made by mixing
    assert any(a == "hands_on_head" and b == "rest" for a, b, _ in triples)
    for a, b, _ in triples:
        assert _bones_key(lib[a], ARM_BONES["r"]) != _bones_key(lib[b], ARM_BONES["r"])

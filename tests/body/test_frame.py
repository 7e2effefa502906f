"""volcap.body.frame: surface tips as the body's extremities, the prior of unseen limbs.

Ground truth: poses of the body model itself (its joints are the truth), and a
voxelised standing pose whose left arm hangs against the trunk, labelled as one
merged BODY_ARM part as the MGDB labels such an arm.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from tests.body.test_fit import make_data
from volcap.body.data import FrameData
from volcap.body.fit import BodyFitParams, FitResult
from volcap.body.frame import body_fields, fit_data, fit_ranked, labelling_key, observed_joints, \
    surface_tips, unseen_limb_prior
from volcap.body.skeleton import JOINTS, BodyDims, Pose, forward_kinematics, rest_offsets, \
    rest_pose, rotation_about

J = {n: i for i, n in enumerate(JOINTS)}


def _positions(pose: Pose, dims: BodyDims) -> np.ndarray:
    return forward_kinematics(pose, rest_offsets(dims))[0]


def test_tips_go_to_the_fitted_extremity_they_lie_next_to():
    dims = BodyDims()
    pos = _positions(rest_pose((0, 0, 1.0)), dims)
    off = np.array([0.0, 0.0, 0.01])
    # A/B say nothing about sides: hand_a lies at the fitted right hand, foot_b alone
    joints = {"head_top": pos[J["head_top"]] + off, "hand_a": pos[J["hand_r"]] + off,
              "hand_b": pos[J["hand_l"]] - off, "foot_b": pos[J["foot_l"]] + 2 * off}
    tips = surface_tips(pos, joints)
    assert sorted(tips) == ["foot_l", "hand_l", "hand_r", "head_top"]
    np.testing.assert_allclose(tips["hand_r"], joints["hand_a"])
    np.testing.assert_allclose(tips["hand_l"], joints["hand_b"])
    np.testing.assert_allclose(tips["foot_l"], joints["foot_b"])
    np.testing.assert_allclose(tips["head_top"], joints["head_top"])


def test_body_fields_report_the_tips_and_the_capsule_ends_elsewhere():
    dims = BodyDims()
    pose = rest_pose((0, 0, 1.0))
    pos = _positions(pose, dims)
    tip = pos[J["hand_l"]] + np.array([0.0, -0.05, 0.0])
    fit = FitResult(pose, pos, 0.0, 0.0, np.ones(len(JOINTS)), 1, {}, tips={"hand_l": tip})
    out = body_fields(fit)["joints"]
    np.testing.assert_allclose(out["hand_l"], tip, atol=1e-5)
    np.testing.assert_allclose(out["hand_r"], pos[J["hand_r"]], atol=1e-5)
    np.testing.assert_allclose(out["head_top"], pos[J["head_top"]], atol=1e-5)


def test_unseen_limb_prior_holds_what_the_polyline_joints_do_not_show():
    dims = BodyDims()
    start = rest_pose((0, 0, 1.0))
    pos = _positions(start, dims)
    named = {"hand_r": pos[J["hand_r"]], "knee_l": pos[J["knee_l"]], "foot_r": pos[J["foot_r"]]}
    prior, factors = unseen_limb_prior(named, start, dims, 2.0)
    # the left arm has no joint at all; the left leg a knee but no foot: below the knee
    assert sorted(JOINTS[j] for j in prior) == ["ankle_l", "elbow_l", "foot_l", "hand_l",
                                                "wrist_l"]
    for j, p in prior.items():
        np.testing.assert_allclose(p, pos[j])
        assert factors[j] == 2.0
    assert unseen_limb_prior(named, start, dims, 0.0) == ({}, {})


def test_observed_joints_drop_only_extremities_at_a_junction_end():
    joints = {n: np.zeros(3) for n in ("head_top", "hand_a", "hand_b", "foot_a", "elbow_a",
                                       "chest", "pelvis")}
    out = observed_joints(joints, {"hand_a", "chest", "pelvis", "foot_b"})
    assert sorted(out) == ["chest", "elbow_a", "foot_a", "hand_b", "head_top", "pelvis"]
    assert observed_joints(joints, ()) == joints


def _standing() -> Pose:
    """Arms hanging at the sides (rest), the right forearm raised forward, legs apart."""
    p = rest_pose((0.0, 0.0, 0.95), rotation_about((0, 0, 1), 0.2))
    rot = p.rotations.copy()
    rot[J["wrist_r"]] = rotation_about((1, 0, 0), -1.3)
    rot[J["knee_l"]] = rotation_about((0, 1, 0), -0.15)
    rot[J["knee_r"]] = rotation_about((0, 1, 0), 0.15)
    return Pose(p.root_m, rot)


@pytest.fixture(scope="module")
def merged_arm():
    """The left arm merged with the trunk (BODY_ARM); the right arm is the frame's ARM_A."""
    dims = BodyDims()
    pose = _standing()
    data = make_data(pose, dims)  # skeleton labels: left arm ARM_A, right arm ARM_B
    labels = data.labels + ("BODY_ARM",)
    old = data.skel_label
    skel_label = old.copy()
    skel_label[np.isin(old, [labels.index("ARM_A"), labels.index("BODY")])] = labels.index("BODY_ARM")
    skel_label[old == labels.index("ARM_B")] = labels.index("ARM_A")
    data = FrameData(data.voxels, data.voxel_label, data.skel, skel_label, labels, data.inside_m,
                     data.origin, data.pitch, data.all_voxels)
    pos = _positions(pose, dims)
    # polyline joints of that frame: no left arm; the right arm, legs, head and trunk
    joints = {n: pos[J[n]] for n in ("pelvis", "chest", "neck", "head_top")}
    joints.update({"shoulder_a": pos[J["shoulder_r"]], "elbow_a": pos[J["elbow_r"]],
                   "hand_a": pos[J["hand_r"]]})
    for x, s in (("a", "l"), ("b", "r")):
        joints.update({f"hip_{x}": pos[J[f"hip_{s}"]], f"knee_{x}": pos[J[f"knee_{s}"]],
                       f"foot_{x}": pos[J[f"foot_{s}"]]})
    return dims, pos, data, joints


def test_an_arm_merged_with_the_trunk_stays_at_its_side(merged_arm):
    dims, pos, data, joints = merged_arm
    fit, _ = fit_data(data, joints, dims, BodyFitParams())
    err = {n: float(np.linalg.norm(fit.positions[J[n]] - pos[J[n]])) for n in ("elbow_l", "hand_l")}
    assert err["hand_l"] < 0.08 and err["elbow_l"] < 0.06, err
    # the output's right hand is the branch's tip, the fitted left hand its capsule end
    out = body_fields(fit)["joints"]
    np.testing.assert_allclose(out["hand_r"], joints["hand_a"], atol=1e-5)
    assert "hand_l" not in fit.tips


def test_a_hand_at_a_junction_end_is_fitted_with_and_without_it(merged_arm):
    dims, pos, data, joints = merged_arm
    # the arm's curve read backwards: its "hand" is at the shoulder's end, a junction
    wrong = {**joints, "hand_a": pos[J["shoulder_r"]] + np.array([0.0, 0.0, 0.05])}
    old, _ = fit_data(data, wrong, dims, replace(BodyFitParams(), junction_hypotheses=False),
                      junction_ends={"hand_a"})
    fit, n = fit_data(data, wrong, dims, BodyFitParams(), junction_ends={"hand_a"})
    one, n1 = fit_data(data, wrong, dims, BodyFitParams())
    dropped, _ = fit_data(data, observed_joints(wrong, {"hand_a"}), dims, BodyFitParams())
    err = lambda f: float(np.linalg.norm(f.positions[J["hand_r"]] - pos[J["hand_r"]]))  # noqa: E731
    # the fit without the wrong tip explains the frame better and is taken (its raised
    # forearm is held straight on from the elbow, so the hand is still 0.2 m off)
    np.testing.assert_array_equal(fit.positions, dropped.positions)
    assert err(fit) < err(old) - 0.1, (err(old), err(fit))
    assert n == 2 * n1  # both hypotheses, each with its facings
    # a right hand at a junction end is kept as a prior but not given as a surface tip
    fit, _ = fit_data(data, joints, dims, BodyFitParams(), junction_ends={"hand_a"})
    assert err(fit) < 0.08 and "hand_r" not in fit.tips


def test_surface_tips_can_be_turned_off(merged_arm):
    dims, _, data, joints = merged_arm
    fit, _ = fit_data(data, joints, dims, replace(BodyFitParams(), surface_tips=False))
    assert fit.tips == {}


def test_labelling_key_ignores_the_letters_of_the_limbs():
    a = {0: "BODY", 1: "ARM_A", 2: "LOWARM_B", 3: "LEG_A", 4: "LEG_B", 5: "HEAD"}
    swapped = {0: "BODY", 1: "ARM_B", 2: "LOWARM_A", 3: "LEG_B", 4: "LEG_A", 5: "HEAD"}
    legs_only = {**a, 3: "LEG_B", 4: "LEG_A"}
    assert labelling_key(a) == labelling_key(swapped) == labelling_key(legs_only)
    # another part is another labelling, and so is an arm renamed without its forearm
    assert labelling_key({**a, 5: "HEAD_UPARM"}) != labelling_key(a)
    assert labelling_key({**a, 1: "ARM_B"}) != labelling_key(a)


def _relabelled(data: FrameData, mapping: dict) -> FrameData:
    """The frame with the skeleton points of some labels given other labels."""
    sl = data.skel_label.copy()
    for old, new in mapping.items():
        sl[data.skel_label == data.labels.index(old)] = data.labels.index(new)
    return replace(data, skel_label=sl)


@pytest.fixture(scope="module")
def two_labellings(merged_arm):
    """The merged-arm frame labelled right, and labelled with a leg and the arm exchanged."""
    dims, pos, data, joints = merged_arm
    wrong = _relabelled(data, {"ARM_A": "LEG_A", "LEG_A": "ARM_A"})
    return dims, pos, {"right": data, "wrong": wrong}, joints


def test_fit_ranked_takes_the_runner_up_the_body_explains_better(two_labellings):
    dims, pos, datas, joints = two_labellings
    calls = []

    def fit_one(labels, joints_):
        calls.append(labels["name"])
        return fit_data(datas[labels["name"]], joints_, dims, BodyFitParams())

    ranked = [({"name": "wrong", 1: "ARM_A"}, joints), ({"name": "right", 1: "ARM_B"}, joints)]
    fit, rank, n = fit_ranked(iter(ranked), fit_one, BodyFitParams(match_recheck_m2=0.0))
    assert calls == ["wrong", "right"] and rank == 1 and n >= 2
    wrong, _ = fit_data(datas["wrong"], joints, dims, BodyFitParams())
    assert fit.selection < wrong.selection
    err = np.linalg.norm(fit.positions - pos, axis=1)
    assert err[J["hand_r"]] < 0.05 and err[J["foot_l"]] < 0.05, err
    # a first fit below the recheck cost, or one match allowed: the runner-up is never labelled
    calls.clear()
    fit, rank, _ = fit_ranked(iter(ranked), fit_one, BodyFitParams(match_recheck_m2=1.0))
    assert calls == ["wrong"] and rank == 0
    calls.clear()
    fit_ranked(iter(ranked), fit_one, BodyFitParams(match_hypotheses=1, match_recheck_m2=0.0))
    assert calls == ["wrong"]


def test_fit_ranked_fits_a_labelling_once(two_labellings):
    dims, _, datas, joints = two_labellings
    calls = []

    def fit_one(labels, joints_):
        calls.append(dict(labels))
        return fit_data(datas["wrong"], joints_, dims, BodyFitParams())

    # the runner-up is the best match with its A/B letters exchanged: the same fit
    ranked = [({0: "ARM_A", 1: "LEG_B"}, joints), ({0: "ARM_B", 1: "LEG_A"}, joints),
              ({0: "ARM_A", 1: "BODY_LEGS"}, joints)]
    _, rank, _ = fit_ranked(iter(ranked), fit_one, BodyFitParams(match_recheck_m2=0.0))
    assert calls == [ranked[0][0], ranked[2][0]] and rank in (0, 2)
    with pytest.raises(ValueError, match="no labelling"):
        fit_ranked(iter([]), fit_one)


def test_fit_ranked_draws_a_runner_up_only_when_it_fits_one(two_labellings):
    dims, _, datas, joints = two_labellings
    drawn = []

    def candidates():
        for name in ("right", "wrong"):
            drawn.append(name)
            yield {"name": name}, joints

    def fit_one(labels, joints_):
        return fit_data(datas[labels["name"]], joints_, dims, BodyFitParams())

    fit_ranked(candidates(), fit_one, BodyFitParams(match_recheck_m2=1.0))
    assert drawn == ["right"]

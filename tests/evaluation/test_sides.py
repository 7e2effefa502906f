"""Side-aware joint scoring, completeness and the field-of-view split, on hand-made frames."""

from __future__ import annotations

import numpy as np
import pytest

from volcap.evaluation.joints import (AB_OPTIMAL, ALL_JOINTS, BY_NAME, CANONICAL_JOINTS,
                                      score_joints, sides_right)
from volcap.evaluation.metrics import Report, evaluate_frame
from volcap.evaluation.report import format_report
from volcap.evaluation.view import joints_in_view
from volcap.hull.cameras import Camera

# A standing figure facing -y, its own left at +x (metres).
GT = {
    "head_top": (0.0, 0.0, 1.75), "neck": (0.0, 0.0, 1.55), "chest": (0.0, 0.0, 1.45),
    "pelvis": (0.0, 0.0, 1.0),
    "shoulder_l": (0.18, 0.0, 1.45), "elbow_l": (0.45, 0.0, 1.45), "wrist_l": (0.70, 0.0, 1.45),
    "hand_l": (0.88, 0.0, 1.45),
    "shoulder_r": (-0.18, 0.0, 1.45), "elbow_r": (-0.45, 0.0, 1.40), "wrist_r": (-0.70, 0.0, 1.35),
    "hand_r": (-0.88, 0.0, 1.30),
    "hip_l": (0.09, 0.0, 0.95), "knee_l": (0.10, 0.0, 0.50), "ankle_l": (0.10, 0.0, 0.08),
    "foot_l": (0.10, -0.15, 0.01),
    "hip_r": (-0.09, 0.0, 0.95), "knee_r": (-0.10, -0.05, 0.52), "ankle_r": (-0.10, 0.0, 0.08),
    "foot_r": (-0.10, -0.15, 0.01),
}
SIXTEEN_AB = {n if n[-2:] not in ("_l", "_r") else n[:-2] + {"_l": "_a", "_r": "_b"}[n[-2:]]: GT[n]
              for n in CANONICAL_JOINTS}


def frame(joints, number=0, **extra):
    return {"frame": number, "topology": None, "joints": {k: list(v) for k, v in joints.items()},
            **extra}


def gt(joints=GT):
    return {"joints": {k: list(v) for k, v in joints.items()}, "pose": "p", "topology": None,
            "gt_version": 2}


def swap(names):
    return {(n[:-2] + {"_l": "_r", "_r": "_l"}[n[-2:]]) if n[-2:] in ("_l", "_r") else n: v
            for n, v in names.items()}


def test_sides_named_right_are_scored_by_name_with_zero_error():
    est = {n: GT[n] for n in ALL_JOINTS}
    s = score_joints(est, GT)
    assert s.naming == {"arm": BY_NAME, "leg": BY_NAME}
    assert s.sides_right == {"arm_l": True, "arm_r": True, "leg_l": True, "leg_r": True}
    assert set(s.errors_mm) == set(ALL_JOINTS) and max(s.errors_mm.values()) == 0.0
    m = evaluate_frame(frame(est), gt())
    assert m.all_16 and m.all_20 and m.frame_naming == BY_NAME
    assert m.mpjpe_mm == 0.0


def test_swapped_names_are_scored_as_named_and_counted_wrong():
    est = swap({n: GT[n] for n in CANONICAL_JOINTS})   # hand_l placed at the right hand ...
    m = evaluate_frame(frame(est), gt())
    assert m.sides_right == {"arm_l": False, "arm_r": False, "leg_l": False, "leg_r": False}
    hand = np.linalg.norm(np.subtract(GT["hand_l"], GT["hand_r"])) * 1000
    assert m.joint_errors_mm["hand_l"] == pytest.approx(hand)
    assert m.mpjpe_mm > 100
    # the same positions under A/B names: the optimal assignment undoes the swap
    ab = {n.replace("_l", "_a").replace("_r", "_b"): v for n, v in est.items()}
    m_ab = evaluate_frame(frame(ab), gt())
    assert m_ab.frame_naming == AB_OPTIMAL and m_ab.mpjpe_mm == pytest.approx(0.0)
    assert m_ab.sides_right == {}


def test_one_swapped_arm_is_one_wrong_limb():
    est = {n: GT[n] for n in CANONICAL_JOINTS}
    est["elbow_l"], est["hand_l"] = GT["elbow_r"], GT["hand_r"]   # shoulder still right
    right = sides_right({k: v for k, v in est.items() if k[-2:] in ("_l", "_r")}, GT)
    assert right["arm_l"] is False and right["arm_r"] and right["leg_l"] and right["leg_r"]


def test_missing_joints_and_the_20_joint_share():
    est16 = {n: GT[n] for n in CANONICAL_JOINTS}
    m16 = evaluate_frame(frame(est16), gt())
    assert m16.all_16 and not m16.all_20 and not m16.has_wrists_ankles
    no_hand = dict(est16)
    del no_hand["hand_r"]
    m_miss = evaluate_frame(frame(no_hand, 1), gt())
    assert not m_miss.all_16 and m_miss.joints_missing == ("hand_r",)
    est20 = {n: GT[n] for n in ALL_JOINTS}
    m20 = evaluate_frame(frame(est20, 2), gt())
    failed = evaluate_frame(frame({}, 3, error="RuntimeError: empty hull"), gt())
    r = Report.from_frames([m16, m_miss, m20, failed])
    s = r.summary
    assert s["all_joints_16"] == pytest.approx(2 / 4)   # the failed frame has none
    assert s["all_joints_20"] == pytest.approx(1 / 4)
    assert r.per_joint["wrist_l"]["n"] == 1 and r.per_joint["wrist_l"]["missing"] == 3
    # without any wrist or ankle estimated the 20-joint share is undefined, not 0
    assert Report.from_frames([m16, m_miss]).summary["all_joints_20"] is None
    assert Report.from_frames([m16, m_miss]).per_joint["hand_r"]["missing"] == 1


def test_mixed_modes_across_frames_and_within_a_frame():
    off = {n: tuple(np.add(v, (0.0, 0.0, 0.1))) for n, v in GT.items()}   # every joint 100 mm off
    named = evaluate_frame(frame({n: GT[n] for n in CANONICAL_JOINTS}, 0), gt())
    ab = evaluate_frame(frame({k: off[n] for k, n in zip(SIXTEEN_AB, CANONICAL_JOINTS)}, 1), gt())
    half = {n: GT[n] for n in CANONICAL_JOINTS if not n.startswith(("hip", "knee", "foot"))}
    half.update({k: v for k, v in SIXTEEN_AB.items() if k.startswith(("hip", "knee", "foot"))})
    mixed = evaluate_frame(frame(half, 2), gt())
    assert mixed.naming == {"arm": BY_NAME, "leg": AB_OPTIMAL} and mixed.frame_naming == "mixed"
    assert mixed.sides_right.keys() == {"arm_l", "arm_r"}
    s = Report.from_frames([named, ab, mixed]).summary
    assert s["mpjpe_by_name_mm"] == pytest.approx(0.0)
    assert s["mpjpe_ab_optimal_mm"] == pytest.approx(100.0)
    assert (s["frames_by_name"], s["frames_ab_optimal"], s["frames_mixed_naming"]) == (1, 1, 1)
    assert s["side_right_rate"] == 1.0 and s["side_limbs"] == 6
    text = format_report(Report.from_frames([named, ab, mixed]))
    assert "1 with sides by name, 1 A/B-optimal, 1 mixed" in text
    assert "limbs with the right side" in text
    bad = dict(half)
    bad["hand_a"] = GT["hand_l"]   # _a and _l in one limb kind
    with pytest.raises(ValueError, match="frame 5: joints: arm joints mix"):
        evaluate_frame(frame(bad, 5), gt())


def _camera():
    # looks at the figure from 4 m in front; 1.7 m wide at that distance
    return Camera.look_at("c", (0.0, -4.0, 1.0), (0.0, 0.0, 1.0), fx=400.0, width=320, height=400)


def test_in_view_means_every_joint_inside_every_image():
    cam = _camera()
    assert joints_in_view(GT, [cam])
    moved = {k: np.add(v, (1.0, 0.0, 0.0)) for k, v in GT.items()}    # a hand leaves the image
    assert not joints_in_view(moved, [cam])
    behind = {"head_top": (0.0, -5.0, 1.0)}
    assert not joints_in_view(behind, [cam])
    assert joints_in_view({}, [cam]) and joints_in_view(GT, [])


def test_out_of_view_frames_are_reported_apart_and_not_scored():
    cam = _camera()
    est = {n: GT[n] for n in CANONICAL_JOINTS}
    inside = evaluate_frame(frame(est, 0), gt(), cameras=[cam])
    moved = {k: tuple(np.add(v, (1.0, 0.0, 0.0))) for k, v in GT.items()}
    outside = evaluate_frame(frame(est, 1), gt(moved), cameras=[cam])   # 1 m off as well
    assert inside.in_view and outside.in_view is False
    r = Report.from_frames([inside, outside])
    assert r.summary["n_frames"] == 1 and r.summary["mpjpe_mm"] == 0.0
    assert r.summary["n_out_of_view"] == 1
    assert r.out_of_view["frames"] == [1]
    assert r.out_of_view["summary"]["mpjpe_mm"] == pytest.approx(1000.0)
    assert "out of view (1 frames, not scored)" in format_report(r)
    assert '"out_of_view"' in r.to_json()


def test_old_ground_truth_is_flagged():
    old = dict(gt())
    del old["gt_version"]
    m = evaluate_frame(frame({n: GT[n] for n in CANONICAL_JOINTS}), old)
    assert m.gt_version == 1
    assert "ground truth version 1" in format_report(Report.from_frames([m]))

"""Ground-truth tests of volcap.evaluation.metrics and `volcap eval`.

The ground truth is hand-made: a small voxel body whose parts are known boxes and a
set of named joints; results are built by hand from it, so every expected number
(errors in mm, label fractions, rates) is known exactly.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from volcap.evaluation import metrics as ev
from volcap.evaluation.report import format_report
from volcap.evaluation.label_accuracy import branch_label_counts, label_counts
from volcap.evaluation.metrics import (ESTIMATE_JOINTS, assign_sides, evaluate, evaluate_frame,
                                       timing_stats)
from volcap.labels import PARTS
from volcap.volume import Volume

PITCH = 0.02
PART_NAMES = list(PARTS)


def _gt_body():
    """A 20x10x40 voxel grid: torso box, head box above, left arm box, right leg box."""
    occ = np.zeros((20, 10, 40), bool)
    parts = np.full(occ.shape, -1, np.int8)

    def put(name, sl):
        occ[sl] = True
        parts[sl] = PART_NAMES.index(name)

    put("torso", np.s_[8:12, 4:6, 15:30])
    put("head", np.s_[8:12, 4:6, 30:36])
    put("upper_arm_l", np.s_[12:16, 4:6, 27:29])
    put("hand_l", np.s_[16:18, 4:6, 27:29])
    put("upper_leg_r", np.s_[4:8, 4:6, 5:15])
    return Volume(occ, origin=(0.0, 0.0, 0.0), pitch=PITCH), parts


GT_JOINTS = {
    "head_top": [0.2, 0.1, 0.72], "neck": [0.2, 0.1, 0.6], "chest": [0.2, 0.1, 0.56],
    "pelvis": [0.2, 0.1, 0.3],
    "shoulder_l": [0.3, 0.1, 0.56], "elbow_l": [0.4, 0.1, 0.5], "wrist_l": [0.45, 0.1, 0.45],
    "hand_l": [0.5, 0.1, 0.4],
    "shoulder_r": [0.1, 0.1, 0.56], "elbow_r": [0.0, 0.1, 0.5], "wrist_r": [-0.05, 0.1, 0.45],
    "hand_r": [-0.1, 0.1, 0.4],
    "hip_l": [0.25, 0.1, 0.28], "knee_l": [0.27, 0.1, 0.15], "ankle_l": [0.28, 0.1, 0.04],
    "foot_l": [0.28, 0.0, 0.01],
    "hip_r": [0.15, 0.1, 0.28], "knee_r": [0.13, 0.1, 0.15], "ankle_r": [0.12, 0.1, 0.04],
    "foot_r": [0.12, 0.0, 0.01],
}
TOPO = "ARM*2+BODY+HEAD+LEG*2/c0"


def _gt(pose="star", topology=TOPO):
    return {"joints": GT_JOINTS, "pose": pose, "topology": topology}


def _centres(vol, parts, name):
    return vol.index_to_world(np.argwhere(parts == PART_NAMES.index(name))).tolist()


def _estimate_names(swap_arms=False, swap_legs=False):
    """Estimate joints = GT joints under A/B names (optionally with A = person's right)."""
    out = {}
    for n in ESTIMATE_JOINTS:
        if n[-2:] in ("_l", "_r"):
            base, side = n[:-2], n[-1]
            swap = swap_arms if base in ev.LIMB_KINDS["arm"] else swap_legs
            ab = {"l": "a", "r": "b"}[side] if not swap else {"l": "b", "r": "a"}[side]
            out[f"{base}_{ab}"] = list(GT_JOINTS[n])
        else:
            out[n] = list(GT_JOINTS[n])
    return out


def _perfect(frame=0, **kw):
    vol, parts = _gt_body()
    branches = [
        {"id": 0, "label": "BODY", "points_m": _centres(vol, parts, "torso")},
        {"id": 1, "label": "HEAD", "points_m": _centres(vol, parts, "head")},
        {"id": 2, "label": "ARM_A", "points_m": _centres(vol, parts, "upper_arm_l")
         + _centres(vol, parts, "hand_l")},
        {"id": 3, "label": "LEG_B", "points_m": _centres(vol, parts, "upper_leg_r")},
    ]
    return {"frame": frame, "model": "m1", "topology": TOPO, "cost": 0.1, "margin": 0.2,
            "branches": branches, "edges": [[0, 1], [0, 2], [0, 3]],
            "joints": _estimate_names(**kw), "timings_ms": {"carve": 2.0, "total": 10.0}}


def test_perfect_result_zero_error_full_accuracy():
    vol, parts = _gt_body()
    m = evaluate_frame(_perfect(), _gt(), vol, parts, PART_NAMES)
    assert m.topology_correct is True
    assert m.label_total == int((parts >= 0).sum()) and m.label_unknown == 0
    assert m.label_accuracy == 1.0
    assert set(m.joint_errors_mm) == set(ESTIMATE_JOINTS)
    assert max(m.joint_errors_mm.values()) == pytest.approx(0.0, abs=1e-9)
    assert m.mpjpe_mm == pytest.approx(0.0, abs=1e-9)
    assert m.extremities_ok and m.joints_missing == ()
    # GT wrists/ankles have no estimate counterpart: neither scored nor "missing"
    assert "wrist_l" not in m.joint_errors_mm and "wrist_l" not in m.joints_missing


@pytest.mark.parametrize("swap_arms,swap_legs", [(True, False), (False, True), (True, True)])
def test_swapped_ab_still_zero_after_assignment(swap_arms, swap_legs):
    vol, parts = _gt_body()
    m = evaluate_frame(_perfect(swap_arms=swap_arms, swap_legs=swap_legs), _gt(),
                       vol, parts, PART_NAMES)
    assert max(m.joint_errors_mm.values()) == pytest.approx(0.0, abs=1e-9)
    assert m.assignment["hand_a"] == ("hand_r" if swap_arms else "hand_l")
    assert m.assignment["foot_a"] == ("foot_r" if swap_legs else "foot_l")


def test_arm_joints_assigned_jointly_not_one_by_one():
    # hand_a sits nearer hand_r alone, but shoulder+elbow+hand together fit the left arm.
    truth = {k: np.asarray(v) for k, v in GT_JOINTS.items()}
    est = {"shoulder_a": truth["shoulder_l"], "elbow_a": truth["elbow_l"],
           "hand_a": truth["hand_r"] + [0.25, 0, 0]}
    a = assign_sides(est, truth)
    assert a == {"shoulder_a": "shoulder_l", "elbow_a": "elbow_l", "hand_a": "hand_l"}
    # the oracle: brute force over both side assignments of the arm
    costs = {}
    for sa in "lr":
        costs[sa] = sum(np.linalg.norm(est[f"{b}_a"] - truth[f"{b}_{sa}"])
                        for b in ("shoulder", "elbow", "hand"))
    assert costs["l"] < costs["r"]


def test_random_relabelled_estimates_recover_noise_only():
    rng = np.random.default_rng(7)
    for _ in range(50):
        noise = {n: rng.normal(0, 0.01, 3) for n in ESTIMATE_JOINTS}
        est = {}
        swap = {"arm": rng.random() < 0.5, "leg": rng.random() < 0.5}
        for n in ESTIMATE_JOINTS:
            p = np.asarray(GT_JOINTS[n]) + noise[n]
            if n[-2:] in ("_l", "_r"):
                kind = "arm" if n[:-2] in ev.LIMB_KINDS["arm"] else "leg"
                side = n[-1] if not swap[kind] else {"l": "r", "r": "l"}[n[-1]]
                est[f"{n[:-2]}_{'a' if side == 'l' else 'b'}"] = p
            else:
                est[n] = p
        m = evaluate_frame({"frame": 0, "joints": est}, _gt())
        for n in ESTIMATE_JOINTS:  # noise (1 cm) << arm/leg separation (>= 10 cm)
            assert m.joint_errors_mm[n] == pytest.approx(np.linalg.norm(noise[n]) * 1000)


def test_lr_names_are_used_as_given():
    est = {"hand_l": GT_JOINTS["hand_r"], "hand_r": GT_JOINTS["hand_l"]}
    m = evaluate_frame({"frame": 0, "joints": est}, _gt())
    assert m.assignment == {"hand_l": "hand_l", "hand_r": "hand_r"}
    assert m.joint_errors_mm["hand_l"] == pytest.approx(600.0)  # 0.5 - (-0.1) m


def test_mixed_ab_and_lr_names_is_an_error():
    est = {"hand_a": GT_JOINTS["hand_l"], "hand_r": GT_JOINTS["hand_r"]}
    with pytest.raises(ValueError, match="frame 4: joints: arm joints mix"):
        evaluate_frame({"frame": 4, "joints": est}, _gt())


def test_known_offsets_give_known_errors_and_extremity_threshold():
    r = _perfect()
    r["joints"]["hand_a"] = list(np.add(GT_JOINTS["hand_l"], [0.03, 0.04, 0.0]))  # 50 mm
    r["joints"]["head_top"] = list(np.add(GT_JOINTS["head_top"], [0.0, 0.0, 0.099]))
    r["joints"]["knee_b"] = list(np.add(GT_JOINTS["knee_r"], [0.0, 0.06, 0.08]))  # 100 mm
    m = evaluate_frame(r, _gt())
    assert m.joint_errors_mm["hand_l"] == pytest.approx(50.0)
    assert m.joint_errors_mm["head_top"] == pytest.approx(99.0)
    assert m.joint_errors_mm["knee_r"] == pytest.approx(100.0)
    assert m.mpjpe_mm == pytest.approx((50 + 99 + 100) / 16)
    assert m.extremity_errors_mm["hand_l"] == pytest.approx(50.0)
    assert m.extremities_ok  # 99 mm is within 10 cm; knees are not extremities
    r["joints"]["foot_a"] = list(np.add(GT_JOINTS["foot_l"], [0.101, 0, 0]))
    assert not evaluate_frame(r, _gt()).extremities_ok


def test_missing_joints_reported_and_fail_extremities():
    r = _perfect()
    del r["joints"]["hand_b"], r["joints"]["elbow_b"]
    m = evaluate_frame(r, _gt())
    assert set(m.joints_missing) == {"hand_r", "elbow_r"}
    assert not m.extremities_ok
    assert "hand_r" not in m.joint_errors_mm
    r["joints"]["toe_a"] = [0.0, 0.0, 0.0]  # no GT counterpart
    assert evaluate_frame(r, _gt()).unmatched_joints == ("toe_a",)


def test_label_not_covering_gives_exact_fraction():
    vol, parts = _gt_body()
    torso = _centres(vol, parts, "torso")      # 4*2*15 = 120 voxels
    head = _centres(vol, parts, "head")        # 4*2*6 = 48 voxels
    branches = [{"label": "HEAD", "points_m": head + torso[:30]},
                {"label": "BODY", "points_m": torso[30:]}]
    c, t, u = label_counts(branches, vol, parts, PART_NAMES)
    assert (c, t, u) == (48 + 90, 168, 0)
    # arm label on the torso: a limb label never covers the torso
    c, t, u = label_counts([{"label": "ARM_A", "points_m": torso}], vol, parts, PART_NAMES)
    assert (c, t) == (0, 120)
    # UNLABELED and labels outside Table 1 cover nothing
    for lab in ("UNLABELED", "NOT_A_LABEL"):
        assert label_counts([{"label": lab, "points_m": head}], vol, parts, PART_NAMES)[:2] == (0, 48)


def test_composite_label_covers_its_parts():
    vol, parts = _gt_body()
    pts = _centres(vol, parts, "torso") + _centres(vol, parts, "upper_arm_l") \
        + _centres(vol, parts, "hand_l")
    c, t, _ = label_counts([{"label": "BODY_ARM", "points_m": pts}], vol, parts, PART_NAMES)
    assert c == t == 120 + 16 + 8  # torso 4x2x15, upper arm 4x2x2, hand 2x2x2
    # BODY_UPARM covers the upper arm but not the hand
    c, t, _ = label_counts([{"label": "BODY_UPARM", "points_m": pts}], vol, parts, PART_NAMES)
    assert (c, t) == (136, 144)


def test_hull_excess_takes_nearest_part_within_3_voxels_else_unknown():
    vol, parts = _gt_body()
    top = vol.index_to_world([10, 4, 35])   # top voxel of the head
    pts = [top + [0, 0, 2 * PITCH], top + [0, 0, 3 * PITCH], top + [0, 0, 4 * PITCH],
           [-1.0, -1.0, -1.0]]               # the last is far outside the grid
    c, t, u = label_counts([{"label": "HEAD", "points_m": pts}], vol, parts, PART_NAMES)
    assert (c, t, u) == (2, 2, 2)


def test_label_counts_match_brute_force():
    from volcap.labels import LABELS

    vol, parts = _gt_body()
    rng = np.random.default_rng(3)
    inside = np.argwhere(parts >= 0)
    for lab in ("HEAD", "BODY", "ARM_B", "BODY_ARM", "LEG_A"):
        idx = rng.integers([2, 0, 2], [21, 10, 39], size=(200, 3))  # around the body
        pts = vol.index_to_world(idx)
        c, t, u = label_counts([{"label": lab, "points_m": pts.tolist()}], vol, parts, PART_NAMES)
        # brute force over all GT voxels; equidistant nearest voxels of different parts
        # may go either way, so the count is bracketed by "all" and "any" of them covered
        c_all = c_any = bt = bu = 0
        for q in idx:
            d = np.linalg.norm(inside - q, axis=1)
            if d.min() > 3:
                bu += 1
                continue
            covered = [PART_NAMES[parts[tuple(v)]] in LABELS[lab].covers
                       for v in inside[d == d.min()]]
            bt += 1
            c_all += all(covered)
            c_any += any(covered)
        assert (t, u) == (bt, bu)
        assert c_all <= c <= c_any


def test_failed_frame_counts_as_failure():
    m = evaluate_frame({"frame": 2, "error": "RuntimeError: empty visual hull",
                        "timings_ms": {"carve": 1.0, "total": 1.5}}, _gt())
    assert m.error.startswith("RuntimeError") and m.topology_correct is False
    assert not m.extremities_ok and len(m.joints_missing) == 16


def test_timing_stats_against_numpy():
    totals = [10.0, 12.0, 11.0, 40.0, 9.0]
    t = [{"carve": x / 2, "thin": 1.0 + i, "total": x, "decode": 5.0}
         for i, x in enumerate(totals)]
    s = timing_stats(t)
    assert s["stages"]["carve"]["median_ms"] == pytest.approx(np.median(totals) / 2)
    assert s["stages"]["thin"]["p95_ms"] == pytest.approx(np.percentile([1, 2, 3, 4, 5], 95))
    assert s["total"]["median_ms"] == 11.0 and "total" not in s["stages"]
    assert s["fps_median"] == pytest.approx(1000 / 11.0)
    assert s["fps_mean"] == pytest.approx(5 * 1000 / sum(totals))
    assert s["fps_with_io_median"] == pytest.approx(1000 / 16.0)
    # without "total": the sum of the compute stages (decode excluded)
    s2 = timing_stats([{"a": 3.0, "b": 2.0, "decode": 100.0}])
    assert s2["total"]["median_ms"] == 5.0 and s2["fps_median"] == pytest.approx(200.0)


def main(argv):
    # Only the eval subcommand: the other commands are other modules' business.
    from volcap.cli.tools import dispatch
    from volcap.cli import COMMANDS

    return dispatch("volcap", "", "volcap.cli", {"eval": COMMANDS["eval"]}, argv)


class FakeCapture:
    """Stands in for volcap.io.capture: gt() / gt_volume() / has_gt() / frames."""

    def __init__(self, gts: dict):
        self.gts = gts
        self.frames = sorted(gts)

    def has_gt(self, f):
        return f in self.gts and self.gts[f] is not None

    def gt(self, f):
        return self.gts[f]

    def gt_volume(self, f):
        vol, parts = _gt_body()
        return vol, parts, PART_NAMES


def _sequence(tmp_path):
    gts = {0: _gt("star"), 1: _gt("star"), 2: _gt("clasp", "ARM_C+BODY+HEAD+LEG*2/c0"),
           3: _gt("clasp", "ARM_C+BODY+HEAD+LEG*2/c0"), 4: _gt("odd", None), 5: None, 6: _gt()}
    frames = [_perfect(0), _perfect(1), _perfect(2), _perfect(3), _perfect(4), _perfect(5)]
    frames[3]["topology"] = "ARM_C+BODY+HEAD+LEG*2/c0"
    frames[1]["timings_ms"] = {"carve": 4.0, "total": 30.0}
    frames.append({"frame": 7, "error": "RuntimeError: no model matched", "timings_ms": {}})
    gts[7] = _gt("clasp", "ARM_C+BODY+HEAD+LEG*2/c0")
    path = tmp_path / "RESULT.json"
    path.write_text(json.dumps({"capture": "x", "mgdb": "y", "frames": frames}))
    return FakeCapture(gts), path


def test_evaluate_sequence_rates_per_pose_and_json(tmp_path):
    cap, path = _sequence(tmp_path)
    rep = evaluate(tmp_path, path, capture=cap)
    s = rep.summary
    assert s["n_frames"] == 6 and s["n_failed"] == 1    # frame 5 has no GT
    assert rep.skipped == {"no_gt": [5], "not_estimated": [6]}
    # topology: frames 0, 1, 3 right; 2 and 7 (failed) wrong; 4 has no GT class
    assert s["topology_evaluated"] == 5 and s["topology_no_gt"] == 1
    assert s["topology_rate"] == pytest.approx(3 / 5)
    assert s["label_accuracy"] == 1.0
    assert s["extremities_within_10cm"] == pytest.approx(5 / 6)
    clasp = rep.per_pose["clasp"]
    assert clasp["n_frames"] == 3 and clasp["topology_rate"] == pytest.approx(1 / 3)
    fails = {f["frame"]: f for f in clasp["topology_failures"]}
    assert fails[2]["predicted"] == TOPO and fails[2]["truth"].startswith("ARM_C")
    assert "error" in fails[7]
    assert rep.per_pose["star"]["topology_rate"] == 1.0
    assert rep.per_joint["hand_l"]["missing"] == 1 and rep.per_joint["hand_l"]["n"] == 5
    assert rep.timings["total"]["median_ms"] == 10.0
    assert rep.floors["topology_rate"]["met"] is False
    assert rep.floors["label_accuracy"]["met"] is True
    back = json.loads(rep.to_json())
    assert back["summary"]["topology_rate"] == pytest.approx(0.6)
    assert len(back["frames"]) == 6 and back["errors"][0]["frame"] == 7
    table = format_report(rep)
    assert "60.0%" in table and "clasp" in table and "no model matched" in table


def test_cli_prints_table_and_writes_json(tmp_path, monkeypatch, capsys):
    cap, path = _sequence(tmp_path)
    monkeypatch.setattr(ev, "_open_capture", lambda d: cap)
    out = tmp_path / "sub" / "metrics.json"
    # frame 7 of the sequence failed in the estimate: exit code 1, report still written
    assert main(["eval", str(tmp_path), str(path), "--out", str(out)]) == 1
    printed = capsys.readouterr().out
    assert "topology correct" in printed and "60.0%" in printed
    assert json.loads(out.read_text())["summary"]["n_frames"] == 6


@pytest.mark.parametrize("content,needle", [
    ("{not json", "not valid JSON"),
    (json.dumps({"nothing": 1}), "frames: missing"),
    (json.dumps({"frames": [{"frame": "x"}]}), "frames[0]: frame"),
    (None, "no such RESULT.json"),
])
def test_cli_bad_result_file_one_line_error(tmp_path, monkeypatch, capsys, content, needle):
    monkeypatch.setattr(ev, "_open_capture", lambda d: FakeCapture({}))
    path = tmp_path / "RESULT.json"
    if content is not None:
        path.write_text(content)
    assert main(["eval", str(tmp_path), str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and str(path) in err and len(err.splitlines()) == 1


def test_cli_missing_capture_dir(tmp_path, capsys):
    path = tmp_path / "RESULT.json"
    path.write_text(json.dumps({"frames": []}))
    assert main(["eval", str(tmp_path / "nope"), str(path)]) == 2
    assert "nope: no such capture directory" in capsys.readouterr().err


def test_bad_joint_coordinates_name_frame_and_joint(tmp_path):
    cap, path = _sequence(tmp_path)
    data = json.loads(path.read_text())
    data["frames"][0]["joints"]["hand_a"] = [1, 2]
    path.write_text(json.dumps(data))
    with pytest.raises(ValueError, match=r"RESULT.json: frame 0: joints: hand_a"):
        evaluate(tmp_path, path, capture=cap)


def test_all_failed_gives_null_metrics_not_nan(tmp_path):
    path = tmp_path / "RESULT.json"
    path.write_text(json.dumps({"frames": [{"frame": 0, "error": "RuntimeError: x",
                                            "timings_ms": {"total": float("nan")}}]}))
    rep = evaluate(tmp_path, path, capture=FakeCapture({0: _gt()}))
    s = json.loads(rep.to_json())["summary"]
    assert s["mpjpe_mm"] is None and s["label_accuracy"] is None
    assert s["topology_rate"] == 0.0 and s["extremities_within_10cm"] == 0.0
    assert "NaN" not in rep.to_json()
    assert "frame 0: RuntimeError: x" in format_report(rep)


def test_branch_label_accuracy_uses_majority_part():
    vol, parts = _gt_body()
    torso = _centres(vol, parts, "torso")
    arm = _centres(vol, parts, "upper_arm_l") + _centres(vol, parts, "hand_l")  # 24 voxels
    branches = [{"label": "ARM_A", "points_m": torso[:5] + arm},   # majority arm: right
                {"label": "HEAD", "points_m": torso[5:]},          # torso labelled head: wrong
                {"label": "BODY", "points_m": []}]                 # no voxels: not counted
    assert branch_label_counts(branches, vol, parts, PART_NAMES) == (1, 2)
    m = evaluate_frame({"frame": 0, "branches": branches}, _gt(), vol, parts, PART_NAMES)
    assert (m.branch_correct, m.branch_total) == (1, 2)
    assert (m.label_correct, m.label_total) == (24, 144)

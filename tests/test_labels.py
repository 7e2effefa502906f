"""Table 1 labels, automatic labelling rules and topology signatures."""

from __future__ import annotations

import pytest

from volcap.labels import (LABEL_NAMES, LABELS, PARTS, covered_parts, label_for_parts,
                           label_side, topology_signature)

PAPER_TABLE_1 = {"FULL": 4, "HEAD": 2, "BODY": 1, "LOWBODY": 1, "ARM_A": 3, "ARM_B": 3,
                 "LOWARM_A": 1, "LOWARM_B": 1, "LEG_A": 3, "LEG_B": 3, "HEAD_BODY_ARMS": 2,
                 "HEAD_UPARM": 3, "HEAD_UPARMS_BODY": 2, "HEAD_BODY_UPARMS": 2, "BODY_ARM": 1,
                 "BODY_UPARM": 1, "BODY_LEGS": 3, "ARM_C": 6, "UNLABELED": 1}


def test_table_1_joint_counts():
    assert {k: v.n_joints for k, v in LABELS.items()} == PAPER_TABLE_1
    assert set(LABEL_NAMES) == set(PAPER_TABLE_1)
    assert LABELS["FULL"].covers == frozenset(PARTS)
    assert LABELS["UNLABELED"].covers == frozenset()
    # section 3.2 colours: head blue, body red, arms cyan, legs green, merged purple/grey
    assert LABELS["HEAD"].color[2] > 200 and LABELS["BODY"].color[0] > 200
    assert LABELS["LEG_A"].color[1] > 150 and LABELS["BODY_ARM"].color == LABELS["BODY_UPARM"].color
    assert LABELS["HEAD_BODY_ARMS"].color == LABELS["FULL"].color


@pytest.mark.parametrize("parts, label", [
    ({"head"}, "HEAD"),
    ({"torso"}, "BODY"),
    ({"upper_arm_l", "lower_arm_l", "hand_l"}, "ARM_A"),
    ({"lower_arm_r", "hand_r"}, "LOWARM_A"),
    ({"hand_r"}, "LOWARM_A"),
    ({"upper_leg_l", "lower_leg_l", "foot_l"}, "LEG_A"),
    ({"foot_l"}, "LEG_A"),
    ({"torso", "upper_arm_l", "lower_arm_l", "hand_l"}, "BODY_ARM"),
    ({"torso", "upper_arm_r"}, "BODY_UPARM"),
    ({"torso", "upper_leg_l", "upper_leg_r", "lower_leg_l", "lower_leg_r"}, "BODY_LEGS"),
    ({"upper_leg_l", "upper_leg_r"}, "BODY_LEGS"),
    ({"head", "torso", "upper_arm_l", "upper_arm_r", "lower_arm_l", "lower_arm_r"},
     "HEAD_BODY_ARMS"),
    ({"head", "torso", "upper_arm_l", "upper_arm_r"}, "HEAD_BODY_UPARMS"),
    ({"head", "upper_arm_l"}, "HEAD_UPARM"),
    ({"upper_arm_l", "lower_arm_l", "upper_arm_r", "lower_arm_r", "hand_l", "hand_r"}, "ARM_C"),
    (set(PARTS), "FULL"),
    (set(), "UNLABELED"),
])
def test_label_for_parts(parts, label):
    assert label_for_parts(parts) == label
    # every label returned covers the parts that made it (composites cover their parts)
    assert set(parts) <= LABELS[label].covers or label == "UNLABELED"


def test_a_touching_hand_does_not_make_a_limb():
    # ownership leaks a touching hand's few voxels into the branch passing by
    assert label_for_parts({"upper_arm_r", "lower_arm_r", "hand_r", "hand_l"}) == "ARM_A"
    assert label_for_parts({"upper_leg_l", "lower_leg_l", "foot_l", "hand_l"}) == "LEG_A"
    assert label_for_parts({"torso", "hand_l"}) == "BODY"


def test_covered_parts_by_coverage_not_composition():
    totals = {"torso": 1000, "upper_arm_l": 100, "lower_arm_l": 60, "hand_l": 20}
    # an arm branch owning shoulder voxels: half its voxels, an eighth of the torso
    arm = {"torso": 120, "upper_arm_l": 100, "lower_arm_l": 60, "hand_l": 20}
    assert covered_parts(arm, totals, branch_share=0.1) == {"upper_arm_l", "lower_arm_l", "hand_l"}
    # a short trunk segment covering no part well stands for its dominant part
    seg = {"torso": 90}
    assert covered_parts(seg, totals, branch_share=0.03) == {"torso"}
    # a whisker covers nothing
    assert covered_parts({"hand_l": 15}, totals, branch_share=0.002) == set()
    # the axial torso only counts where the branch's path runs through it ...
    loop = {"torso": 300, "upper_arm_l": 100, "lower_arm_l": 60}
    assert "torso" not in covered_parts(loop, totals, path_share={"torso": 0.08})
    assert "torso" in covered_parts(loop, totals, path_share={"torso": 0.6})
    # ... unless the branch owns most of it (the FULL pose's single branch)
    assert "torso" in covered_parts({"torso": 900, "upper_arm_l": 100}, totals,
                                    path_share={"torso": 0.05})


def test_label_side():
    assert label_side({"upper_arm_l", "hand_l", "torso"}) == "l"
    assert label_side({"upper_arm_l", "hand_r"}) is None
    assert label_side({"torso"}) is None


def test_topology_signature():
    free = ["HEAD", "BODY", "ARM_A", "ARM_B", "LEG_A", "LEG_B", "UNLABELED"]
    assert topology_signature(free, 0) == "ARM*2+BODY+HEAD+LEG*2/c0"
    # pieces of one part and whiskers do not change the class; instances and loops do
    assert topology_signature(free + ["ARM_A", "BODY"], 0) == "ARM*2+BODY+HEAD+LEG*2/c0"
    assert topology_signature(free + ["LOWBODY"], 0) == "ARM*2+BODY+HEAD+LEG*2/c0"
    assert topology_signature(["LOWBODY", "HEAD"], 0) == "BODY+HEAD/c0"
    assert topology_signature(["HEAD", "BODY", "ARM_A", "LEG_A", "LEG_B"], 0) == \
        "ARM+BODY+HEAD+LEG*2/c0"
    assert topology_signature(free, 1).endswith("/c1")
    assert topology_signature(["UNLABELED"], 0) == "EMPTY/c0"


def test_canonical_topology_rewrites_old_names_and_keeps_others():
    from volcap.labels import canonical_topology
    assert canonical_topology("ARM*2+BODY+HEAD+LEG*2+LOWBODY/c0") == "ARM*2+BODY+HEAD+LEG*2/c0"
    assert canonical_topology("ARM_C+BODY+HEAD+LEG*2/c1") == "ARM_C+BODY+HEAD+LEG*2/c1"
    assert canonical_topology("ARM+BODY_ARM+HEAD_UPARM+LEG*2/c2") == "ARM+BODY_ARM+HEAD_UPARM+LEG*2/c2"
    assert canonical_topology("EMPTY/c0") == "EMPTY/c0"
    for other in (None, "", "free", "x/cy"):
        assert canonical_topology(other) == other

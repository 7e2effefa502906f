id: syn-3748
topology: ARM*2+BODY+HEAD+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: UNLABELED, length: 0.03536329846866528, volume: 0.0026809651474530827,
  height: 0.9523809523809523}
- {id: 1, label: ARM_B, length: 0.16133655529685215, volume: 0.11778373547810544,
  height: 0.8829816017316018}
- {id: 2, label: UNLABELED, length: 0.02719554203020805, volume: 0.0025618111408996125,
  height: 0.9593073593073592}
- {id: 3, label: UNLABELED, length: 0.0231681927988917, volume: 0.00172773309502532,
  height: 0.9935064935064934}
- {id: 4, label: LEG_B, length: 0.22996942875697293, volume: 0.2432529043789097, height: 0.24992784992784992}
- {id: 5, label: BODY, length: 0.07084307472021208, volume: 0.16866249627643728, height: 0.610898905016552}
- {id: 6, label: HEAD, length: 0.026989187492997474, volume: 0.030563002680965144,
  height: 0.8961038961038961}
- {id: 7, label: ARM_A, length: 0.05347546670947043, volume: 0.09258266309204646,
  height: 0.7926013380558834}
- {id: 8, label: LEG_A, length: 0.22065462999686955, volume: 0.23503127792672027,
  height: 0.26920995670995673}
- {id: 9, label: HEAD_UPARM, length: 0.15100462372886037, volume: 0.10515341078343758,
  height: 0.9109274563820017}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 7]
- [2, 3]
- [2, 6]
- [4, 5]
- [4, 8]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]

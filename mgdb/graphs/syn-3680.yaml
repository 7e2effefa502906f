id: syn-3680
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.0367229903754264, volume: 0.002596278667243617,
  height: 0.9071134626690184}
- {id: 1, label: ARM_A, length: 0.19649817526403926, volume: 0.10675650615070778,
  height: 0.8564814814814815}
- {id: 2, label: UNLABELED, length: 0.024519592026483305, volume: 0.001050874698646226,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.2830540061622581, volume: 0.24794461272176546, height: 0.2503832808843701}
- {id: 4, label: BODY_ARM, length: 0.09148082503505606, volume: 0.21122581442789146,
  height: 0.6543209876543209}
- {id: 5, label: HEAD_UPARM, length: 0.11392825222388211, volume: 0.1914446436298448,
  height: 0.8825102880658436}
- {id: 6, label: LEG_A, length: 0.25379615891285473, volume: 0.23898126970390057,
  height: 0.2725194330132602}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]

id: syn-0767
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.21265246134285082, volume: 0.11039620724686758,
  height: 0.8277777777777778}
- {id: 1, label: LEG_B, length: 0.29644953000295005, volume: 0.2520600519245964, height: 0.22857142857142848}
- {id: 2, label: BODY_ARM, length: 0.10133478578650619, volume: 0.24619031493396543,
  height: 0.5714285714285714}
- {id: 3, label: HEAD_UPARM, length: 0.10456780280912362, volume: 0.17338300033863865,
  height: 0.761904761904762}
- {id: 4, label: LEG_A, length: 0.28499542005856926, volume: 0.21797042555593182,
  height: 0.2380952380952381}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

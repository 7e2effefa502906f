id: syn-1628
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat+arm_on_body_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.15541611834061464, volume: 0.06547544670748469,
  height: 0.13240857503152587}
- {id: 1, label: ARM_A, length: 0.2407713076499633, volume: 0.10383606147694614, height: 0.5668958223162349}
- {id: 2, label: LEG_A, length: 0.12162924609225113, volume: 0.17818318130700986,
  height: 0.38797814207650266}
- {id: 3, label: BODY_ARM, length: 0.10374486447538893, volume: 0.2509059102836436,
  height: 0.5983606557377049}
- {id: 4, label: HEAD_UPARM, length: 0.10112616133204483, volume: 0.14881919280269898,
  height: 0.8688524590163935}
- {id: 5, label: LEG_A, length: 0.2773123021097371, volume: 0.2527802074222167, height: 0.23145979703356753}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]

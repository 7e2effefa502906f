id: syn-1223
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.2093611313645636, volume: 0.11069485326911069, height: 0.8688683827100536}
- {id: 1, label: LEG_B, length: 0.28763549164669594, volume: 0.246008384622246, height: 0.2622401073105297}
- {id: 2, label: BODY_ARM, length: 0.0978419488054219, volume: 0.20738560342520737,
  height: 0.6549295774647887}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.12290531314737135, volume: 0.21487824458121488,
  height: 0.8747220163083766}
- {id: 4, label: LEG_A, length: 0.2822561150359473, volume: 0.22103291410222103, height: 0.2746478873239437}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

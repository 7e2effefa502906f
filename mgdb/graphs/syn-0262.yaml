id: syn-0262
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l+arms_forward+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
  left_arm_pose: arms_forward
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1630754449278701, volume: 0.09359137055837563, height: 0.7425213675213675}
- {id: 1, label: LEG_B, length: 0.2427215217728556, volume: 0.2209708121827411, height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.09436459079771906, volume: 0.23144035532994922, height: 0.6535947712418301}
- {id: 3, label: HEAD, length: 0.07952183155235527, volume: 0.10993020304568528, height: 0.8949652777777777}
- {id: 4, label: LEG_A, length: 0.2543087656096454, volume: 0.25142766497461927, height: 0.25966183574879215}
- {id: 5, label: ARM_A, length: 0.16600784533955457, volume: 0.09263959390862944,
  height: 0.8319892473118278}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

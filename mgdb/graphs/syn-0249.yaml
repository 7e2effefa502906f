id: syn-0249
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l+rest+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
  left_arm_pose: rest
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: LEG_B, length: 0.2603146571820266, volume: 0.26236999684840845, height: 0.26900933095096274}
- {id: 1, label: ARM_B, length: 0.19640759798390844, volume: 0.10683895367160416,
  height: 0.7725197177251971}
- {id: 2, label: BODY, length: 0.08171898661555999, volume: 0.1947683580208005, height: 0.692066210045662}
- {id: 3, label: HEAD, length: 0.074092639118827, volume: 0.10384494169555625, height: 0.9099804305283757}
- {id: 4, label: LEG_A, length: 0.23274150425804035, volume: 0.24093917428301292,
  height: 0.44381334224301155}
- {id: 5, label: ARM_A, length: 0.15472461484163746, volume: 0.09123857548061771,
  height: 0.756998213222156}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

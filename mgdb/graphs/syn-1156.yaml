id: syn-1156
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.13793103074589608, volume: 0.25670737142347805,
  height: 0.8713963963963964}
- {id: 1, label: LEG_B, length: 0.2748265501856462, volume: 0.24993314912202513, height: 0.4542619542619543}
- {id: 2, label: BODY_ARM, length: 0.0777806309011462, volume: 0.11917283180319102,
  height: 0.6561561561561563}
- {id: 3, label: LEG_A, length: 0.31573937147464504, volume: 0.2592031375345396, height: 0.27849588719153934}
- {id: 4, label: ARM_A, length: 0.19372241669266635, volume: 0.11498351011676619,
  height: 0.6696043869956915}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

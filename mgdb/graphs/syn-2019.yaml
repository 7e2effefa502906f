id: syn-2019
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.12024581111922317, volume: 0.21079340294720408,
  height: 0.7640449438202248}
- {id: 1, label: BODY_ARM, length: 0.09018001111774113, volume: 0.17888162388991902,
  height: 0.5842696629213484}
- {id: 2, label: ARM_A, length: 0.20867073575477113, volume: 0.11076412608568362,
  height: 0.8314606741573034}
- {id: 3, label: LEG_B, length: 0.2725502821007241, volume: 0.23938713769883868, height: 0.39249233912155257}
- {id: 4, label: LEG_A, length: 0.30835315990754053, volume: 0.26017370937835466,
  height: 0.2282441066314166}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

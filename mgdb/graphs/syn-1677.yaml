id: syn-1677
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.1817529068313087, volume: 0.10210526315789473, height: 0.8343602754621239}
- {id: 1, label: LEG_B, length: 0.26753733978369, volume: 0.25473684210526315, height: 0.2280237937871778}
- {id: 2, label: BODY, length: 0.0835583184978372, volume: 0.20565789473684207, height: 0.6011235955056181}
- {id: 3, label: HEAD_UPARM, length: 0.24630082678878493, volume: 0.2026315789473684,
  height: 0.7982878544676296}
- {id: 4, label: LEG_A, length: 0.2208506080983791, volume: 0.23486842105263156, height: 0.4107974787613045}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

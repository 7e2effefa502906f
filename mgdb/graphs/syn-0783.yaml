id: syn-0783
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.164903262828563, volume: 0.0927246790299572, height: 0.7119482496194824}
- {id: 1, label: LEG_B, length: 0.2633865949010127, volume: 0.24448589926478653, height: 0.4072338380197068}
- {id: 2, label: HEAD_UPARM, length: 0.0891096755331594, volume: 0.14726215296828704,
  height: 0.9035007610350076}
- {id: 3, label: BODY, length: 0.019717876527019926, volume: 0.022495336332711505,
  height: 0.7808219178082191}
- {id: 4, label: LOWBODY, length: 0.08452513958112787, volume: 0.16756282234170963,
  height: 0.66470971950424}
- {id: 5, label: LEG_A, length: 0.28684945120430355, volume: 0.22835509711401292,
  height: 0.25660115147905493}
- {id: 6, label: ARM_A, length: 0.09150799942481351, volume: 0.09711401294853504,
  height: 0.7211567732115678}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]

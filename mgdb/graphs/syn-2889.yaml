id: syn-2889
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.304601764533866, volume: 0.2547071129707113, height: 0.45883065213630836}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.11809142272190296, volume: 0.22322175732217572,
  height: 0.8902439024390244}
- {id: 2, label: ARM_A, length: 0.13104732730652244, volume: 0.08901673640167364,
  height: 0.7280487804878047}
- {id: 3, label: BODY_ARM, length: 0.10459038716129267, volume: 0.18744769874476985,
  height: 0.6885162601626017}
- {id: 4, label: LEG_A, length: 0.341669098276416, volume: 0.24560669456066941, height: 0.2706703482129161}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]

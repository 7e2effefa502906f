id: syn-2455
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LOWBODY, length: 0.0785722672637535, volume: 0.16856089694363385,
  height: 0.577777777777778}
- {id: 1, label: ARM_B, length: 0.19496197018559416, volume: 0.10244202119490092,
  height: 0.6932098765432096}
- {id: 2, label: HEAD, length: 0.08012159612219336, volume: 0.12302257717708494, height: 0.7719576719576718}
- {id: 3, label: LEG_B, length: 0.20450934046262326, volume: 0.20357855936108127,
  height: 0.402046783625731}
- {id: 4, label: BODY, length: 0.019458360760078182, volume: 0.025956074335739515,
  height: 0.674074074074074}
- {id: 5, label: LEG_A, length: 0.25231175118719484, volume: 0.29204423283673786,
  height: 0.24955555555555559}
- {id: 6, label: ARM_A, length: 0.1700647140185628, volume: 0.08439563815082168, height: 0.8498677248677248}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]

id: syn-2346
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17221025129554374, volume: 0.10403200984918437,
  height: 0.6792592592592592}
- {id: 1, label: LEG_B, length: 0.24639906592495095, volume: 0.25423207140658666,
  height: 0.23958333333333334}
- {id: 2, label: BODY, length: 0.08346253452793279, volume: 0.16912896275777164, height: 0.5840277777777778}
- {id: 3, label: HEAD, length: 0.09203430226874983, volume: 0.1268082486919052, height: 0.777124183006536}
- {id: 4, label: ARM_A, length: 0.18758973314752697, volume: 0.10995690981840567,
  height: 0.8336917562724013}
- {id: 5, label: LEG_A, length: 0.2183041128352959, volume: 0.23584179747614653, height: 0.40583333333333327}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]

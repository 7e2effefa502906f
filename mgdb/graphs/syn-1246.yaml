id: syn-1246
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.22063856094800416, volume: 0.11314035247922564,
  height: 0.7781168265039233}
- {id: 1, label: ARM_A, length: 0.09954712972786722, volume: 0.19532462788786412,
  height: 0.6824324324324325}
- {id: 2, label: HEAD_UPARM, length: 0.1074547836600712, volume: 0.18117066934526527,
  height: 0.891891891891892}
- {id: 3, label: LEG_B, length: 0.32156551571201925, volume: 0.29714181353301067,
  height: 0.29054054054054057}
- {id: 4, label: LEG_A, length: 0.25079400995203815, volume: 0.21322253675463426,
  height: 0.44777209642074517}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

id: syn-2835
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.019274807797261203, volume: 0.0018722696068233827,
  height: 0.9779411764705884}
- {id: 1, label: ARM_B, length: 0.16634145153185906, volume: 0.09226128562513003,
  height: 0.7861519607843139}
- {id: 2, label: UNLABELED, length: 0.01638238734054945, volume: 0.0007281048470979821,
  height: 0.9375}
- {id: 3, label: LEG_B, length: 0.23291031524163816, volume: 0.27844809652589975,
  height: 0.23209718670076718}
- {id: 4, label: BODY, length: 0.05909206875290425, volume: 0.16684002496359476, height: 0.5607088989441931}
- {id: 5, label: HEAD, length: 0.07224938071103938, volume: 0.10921572706469732, height: 0.79281045751634}
- {id: 6, label: LEG_A, length: 0.24196837098897253, volume: 0.2606615352610776, height: 0.23209718670076723}
- {id: 7, label: ARM_A, length: 0.19178121763577602, volume: 0.08997295610567922,
  height: 0.73403720462544}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]

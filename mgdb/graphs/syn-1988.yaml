id: syn-1988
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1944481608650236, volume: 0.0980981952260819, height: 0.8055555555555556}
- {id: 1, label: LOWBODY, length: 0.07517560427214988, volume: 0.1887250145546284,
  height: 0.6666666666666666}
- {id: 2, label: LEG_B, length: 0.2138926661458351, volume: 0.2217155055307588, height: 0.30555555555555547}
- {id: 3, label: BODY, length: 0.016323260971584243, volume: 0.01465165922763439,
  height: 0.7847222222222222}
- {id: 4, label: HEAD, length: 0.07382044192198133, volume: 0.11963904521637882, height: 0.9027777777777778}
- {id: 5, label: LEG_A, length: 0.26746125924348163, volume: 0.2540267805162042, height: 0.2740162037037037}
- {id: 6, label: ARM_A, length: 0.15887860657994426, volume: 0.10314379972831361,
  height: 0.8499103942652325}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]

id: syn-2819
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11545037121931652, volume: 0.09737939249553304,
  height: 0.646875}
- {id: 1, label: LEG_B, length: 0.2648115538405692, volume: 0.2602739726027397, height: 0.24558423913043476}
- {id: 2, label: BODY, length: 0.07428989202652794, volume: 0.14939448084177087, height: 0.6015625}
- {id: 3, label: UNLABELED, length: 0.012936538445311379, volume: 0.007345642247369465,
  height: 0.7343749999999999}
- {id: 4, label: HEAD_UPARM, length: 0.08789540816208244, volume: 0.14065912249354773,
  height: 0.8749999999999999}
- {id: 5, label: LEG_A, length: 0.278645245808163, volume: 0.24756799682350603, height: 0.24422554347826078}
- {id: 6, label: ARM_A, length: 0.16597099049802946, volume: 0.09737939249553304,
  height: 0.6574074074074074}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]

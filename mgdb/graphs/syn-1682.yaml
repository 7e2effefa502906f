id: syn-1682
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.20851523695593097, volume: 0.09744597249508839,
  height: 0.9362139917695471}
- {id: 1, label: LEG_B, length: 0.2359751610897413, volume: 0.22239685658153238, height: 0.2840223944875107}
- {id: 2, label: BODY, length: 0.09479369989151744, volume: 0.23693516699410605, height: 0.701388888888889}
- {id: 3, label: HEAD_UPARM, length: 0.2043507422823425, volume: 0.20681074001309757,
  height: 0.9593079922027291}
- {id: 4, label: LEG_A, length: 0.2563651597804678, volume: 0.2364112639161755, height: 0.26812450748620953}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

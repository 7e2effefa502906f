id: syn-2841
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1793144752255123, volume: 0.1002584535860435, height: 0.7999999999999998}
- {id: 1, label: BODY, length: 0.08024713741115591, volume: 0.17488692655610594, height: 0.7159810126582279}
- {id: 2, label: HEAD, length: 0.06691278215076053, volume: 0.10855050613827266, height: 0.9168173598553345}
- {id: 3, label: LEG_B, length: 0.26815985674226955, volume: 0.2949601550721516, height: 0.29275028768699646}
- {id: 4, label: ARM_A, length: 0.18751766037590947, volume: 0.08615119534783544,
  height: 0.8626582278481012}
- {id: 5, label: LEG_A, length: 0.2178480880943922, volume: 0.23519276329959074, height: 0.472573839662447}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]

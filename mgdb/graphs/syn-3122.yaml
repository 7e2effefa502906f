id: syn-3122
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10793065456338272, volume: 0.08522404991491775,
  height: 0.6249084249084248}
- {id: 1, label: LEG_B, length: 0.24526097463868007, volume: 0.2619115144639818, height: 0.2451770451770452}
- {id: 2, label: LOWBODY, length: 0.054987130637414984, volume: 0.10954339194554734,
  height: 0.576068376068376}
- {id: 3, label: BODY, length: 0.015570135358236903, volume: 0.010138967668746455,
  height: 0.6803418803418801}
- {id: 4, label: HEAD_UPARM, length: 0.10612636513223245, volume: 0.16952637549631308,
  height: 0.8535897435897437}
- {id: 5, label: LEG_A, length: 0.25799607279131287, volume: 0.26474758933635845,
  height: 0.24347319347319335}
- {id: 6, label: ARM_A, length: 0.21212866687874007, volume: 0.09890811117413499,
  height: 0.791129591129591}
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

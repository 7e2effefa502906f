id: syn-2750
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17471016640428463, volume: 0.09753180384908121,
  height: 0.8823731138545952}
- {id: 1, label: LEG_B, length: 0.2546259195350065, volume: 0.26291181907143635, height: 0.2816555872111427}
- {id: 2, label: BODY, length: 0.07026133700596292, volume: 0.1756007393715342, height: 0.6970164609053499}
- {id: 3, label: UNLABELED, length: 0.012507422212071243, volume: 0.008481026421659236,
  height: 0.8024691358024693}
- {id: 4, label: HEAD, length: 0.06950966954137436, volume: 0.10851364575405023, height: 0.9074074074074074}
- {id: 5, label: LEG_A, length: 0.2481314823440451, volume: 0.2525823638142873, height: 0.29638028050726467}
- {id: 6, label: ARM_A, length: 0.17025400295725518, volume: 0.09437860171795151,
  height: 0.856400259909032}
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

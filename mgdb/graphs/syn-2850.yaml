id: syn-2850
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+walk_l+kick_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: walk_l
  left_arm_pose: kick_r
  right_arm_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2385548839775413, volume: 0.25473134653034585, height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.20354101014932513, volume: 0.09712856210572111,
  height: 0.9098765432098765}
- {id: 2, label: BODY, length: 0.07729626948886466, volume: 0.18653469654122254, height: 0.7039457758412008}
- {id: 3, label: HEAD, length: 0.06461626477577814, volume: 0.10593865564498585, height: 0.9127572016460906}
- {id: 4, label: LEG_A, length: 0.24479866931245128, volume: 0.26169240809223404,
  height: 0.2816555872111427}
- {id: 5, label: ARM_A, length: 0.1711929022960396, volume: 0.09397433108549053, height: 0.819047619047619}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

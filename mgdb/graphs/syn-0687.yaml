id: syn-0687
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.20951136220294103, volume: 0.10640110767919905,
  height: 0.7925091911764706}
- {id: 1, label: LEG_B, length: 0.2287762699742155, volume: 0.25678986047502395, height: 0.22482638888888887}
- {id: 2, label: BODY, length: 0.07778537669645244, volume: 0.16924060070295027, height: 0.5251116071428571}
- {id: 3, label: LEG_A, length: 0.23501949385613238, volume: 0.2596655660879753, height: 0.23437500000000003}
- {id: 4, label: HEAD, length: 0.08741510654571194, volume: 0.11449568644158058, height: 0.7796875}
- {id: 5, label: ARM_A, length: 0.16149239072454674, volume: 0.09340717861327086,
  height: 0.5678124999999999}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]

id: syn-2422
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+rest
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15530892586066153, volume: 0.09347726228755168,
  height: 0.7239804755156668}
- {id: 1, label: LEG_B, length: 0.2303081603328289, volume: 0.24184657785943958, height: 0.2783445059749343}
- {id: 2, label: BODY, length: 0.01608500549045919, volume: 0.015388148828663299,
  height: 0.78234398782344}
- {id: 3, label: HEAD, length: 0.07447747002520211, volume: 0.1250956974429643, height: 0.9038051750380518}
- {id: 4, label: LOWBODY, length: 0.060373208105111126, volume: 0.1598530087276068,
  height: 0.6719353705655076}
- {id: 5, label: LEG_A, length: 0.23390726650280877, volume: 0.25325371306078703,
  height: 0.3007610350076103}
- {id: 6, label: ARM_A, length: 0.17257974840683443, volume: 0.10963099065992957,
  height: 0.8536244292237443}
- {id: 7, label: UNLABELED, length: 0.018923446301996404, volume: 0.000382789771857296,
  height: 0.8575342465753425}
- {id: 8, label: UNLABELED, length: 0.01782086292253827, volume: 0.000382789771857296,
  height: 0.8438356164383561}
- {id: 9, label: UNLABELED, length: 0.020215906051559332, volume: 0.0006890215893431327,
  height: 0.836986301369863}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
- [7, 9]
- [8, 9]

id: syn-3565
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat+arm_raised_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
  left_arm_pose: arm_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17846632989456518, volume: 0.14245606154191703,
  height: 0.47435897435897434}
- {id: 1, label: LEG_B, length: 0.14497846301746248, volume: 0.08821382447077321,
  height: 0.13736263736263737}
- {id: 2, label: LEG_A, length: 0.09136530709540891, volume: 0.15632545342242687,
  height: 0.33455433455433453}
- {id: 3, label: LOWBODY, length: 0.06211542932341163, volume: 0.12403840754674604,
  height: 0.4865220249835634}
- {id: 4, label: LEG_A, length: 0.2426489270429498, volume: 0.25419731596383854, height: 0.20431420431420425}
- {id: 5, label: BODY, length: 0.024743061905895106, volume: 0.032792408332865404,
  height: 0.5897435897435896}
- {id: 6, label: HEAD, length: 0.08768008536144226, volume: 0.1278005502835645, height: 0.7179487179487178}
- {id: 7, label: ARM_A, length: 0.16800239635886466, volume: 0.0741759784378685, height: 0.8076923076923077}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]

id: syn-2430
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1593465535915559, volume: 0.11493631802392898, height: 0.8299086757990867}
- {id: 1, label: BODY, length: 0.07365278680826319, volume: 0.18263218834426861, height: 0.6658512720156556}
- {id: 2, label: LEG_B, length: 0.23226900896379998, volume: 0.24639135468930912,
  height: 0.2842465753424658}
- {id: 3, label: HEAD, length: 0.0821055071146384, volume: 0.1299884214588962, height: 0.8959760273972602}
- {id: 4, label: LEG_A, length: 0.22469258559483068, volume: 0.22253956001543804,
  height: 0.28767123287671226}
- {id: 5, label: ARM_A, length: 0.17053474102710672, volume: 0.10204554226167503,
  height: 0.8563411400795401}
- {id: 6, label: UNLABELED, length: 0.019069159485031864, volume: 0.00038595137012736397,
  height: 0.8575342465753425}
- {id: 7, label: UNLABELED, length: 0.017958086059351768, volume: 0.00038595137012736397,
  height: 0.8438356164383561}
- {id: 8, label: UNLABELED, length: 0.020371571355421458, volume: 0.0006947124662292551,
  height: 0.836986301369863}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]

id: syn-1996
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat+kick_r+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
  left_arm_pose: kick_r
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1834466858587712, volume: 0.10430839002267575, height: 0.7916666666666667}
- {id: 1, label: LEG_A, length: 0.2086033877807225, volume: 0.2568707482993198, height: 0.2263271162123386}
- {id: 2, label: LOWBODY, length: 0.08199262856933888, volume: 0.07891156462585035,
  height: 0.4352240896358544}
- {id: 3, label: UNLABELED, length: 0.011087283417777467, volume: 0.00290249433106576,
  height: 0.44117647058823534}
- {id: 4, label: BODY, length: 0.05420669651083928, volume: 0.11383219954648528, height: 0.5452488687782806}
- {id: 5, label: HEAD, length: 0.07638126334639417, volume: 0.1124716553287982, height: 0.7785467128027684}
- {id: 6, label: LEG_A, length: 0.04218468993782564, volume: 0.1030385487528345, height: 0.3939950980392157}
- {id: 7, label: ARM_A, length: 0.18019929573064128, volume: 0.1034013605442177, height: 0.6629901960784313}
- {id: 8, label: LEG_B, length: 0.1618980688476896, volume: 0.12426303854875284, height: 0.18094002306805076}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 8]

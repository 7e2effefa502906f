id: syn-0144
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.15272773098180145, volume: 0.09734100450940755,
  height: 0.7020547945205481}
- {id: 1, label: LEG_B, length: 0.2589483600250563, volume: 0.25174933913854763, height: 0.26891006551518754}
- {id: 2, label: BODY, length: 0.08129619199985724, volume: 0.19359353133260765, height: 0.6789383561643836}
- {id: 3, label: HEAD, length: 0.07990516210389123, volume: 0.11320167936557299, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.2379039838083678, volume: 0.2441299953350956, height: 0.44950621216948083}
- {id: 5, label: ARM_A, length: 0.18921857108102613, volume: 0.09998445031876846,
  height: 0.684931506849315}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

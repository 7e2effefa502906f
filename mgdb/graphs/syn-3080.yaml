id: syn-3080
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.01755583524127167, volume: 0.0013759364011619018,
  height: 0.4310344827586207}
- {id: 1, label: UNLABELED, length: 0.03229359668487121, volume: 0.0027518728023238036,
  height: 0.41379310344827586}
- {id: 2, label: ARM_B, length: 0.15546082937516265, volume: 0.09570402079192784,
  height: 0.5906562847608453}
- {id: 3, label: BODY, length: 0.07894368966475178, volume: 0.18445191866687047, height: 0.551273382916385}
- {id: 4, label: UNLABELED, length: 0.01473776144359955, volume: 0.008408500229322732,
  height: 0.6551724137931034}
- {id: 5, label: HEAD, length: 0.07613587456182071, volume: 0.1190184987005045, height: 0.7528735632183908}
- {id: 6, label: ARM_A, length: 0.15742637595477235, volume: 0.10097844366304845,
  height: 0.8279569892473119}
- {id: 7, label: LEG_B, length: 0.24583335017137392, volume: 0.25256077052438464,
  height: 0.22077479778629203}
- {id: 8, label: LEG_A, length: 0.2216126869023761, volume: 0.23475003822045556, height: 0.22996834915875405}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]

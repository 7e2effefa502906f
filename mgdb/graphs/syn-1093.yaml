id: syn-1093
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.027001049785758697, volume: 0.0007176175098672408,
  height: 0.8988764044943819}
- {id: 1, label: ARM_B, length: 0.18474772136230835, volume: 0.10898815931108718,
  height: 0.7574355584930602}
- {id: 2, label: LEG_B, length: 0.19989193941757058, volume: 0.22434517402224616,
  height: 0.37522176227084575}
- {id: 3, label: BODY, length: 0.07288068881831201, volume: 0.15742734122712596, height: 0.5625468164794007}
- {id: 4, label: LEG_A, length: 0.24247896967628163, volume: 0.2763724434876211, height: 0.23667224480038243}
- {id: 5, label: HEAD, length: 0.0822921601438654, volume: 0.12540365984930033, height: 0.7464887640449437}
- {id: 6, label: ARM_A, length: 0.19070747079590325, volume: 0.10674560459275208,
  height: 0.8205652025876744}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]

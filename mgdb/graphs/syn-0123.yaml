id: syn-0123
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.2250260186530398, volume: 0.20597692453187064, height: 0.2549407114624505}
- {id: 1, label: ARM_B, length: 0.19044972628160325, volume: 0.16200113485908835,
  height: 0.7253628724216961}
- {id: 2, label: UNLABELED, length: 0.01271036608375367, volume: 0.008700586343862305,
  height: 0.5584415584415584}
- {id: 3, label: BODY, length: 0.06635089308758461, volume: 0.14705882352941177, height: 0.6696428571428571}
- {id: 4, label: HEAD, length: 0.07766622859537742, volume: 0.11102704747493854, height: 0.8953399541634834}
- {id: 5, label: UNLABELED, length: 0.01271036608375367, volume: 0.007849442027614905,
  height: 0.5584415584415584}
- {id: 6, label: ARM_A, length: 0.19044972628160328, volume: 0.1597314166824286, height: 0.7253628724216961}
- {id: 7, label: LEG_A, length: 0.22463667493328424, volume: 0.19765462455078497,
  height: 0.2549407114624505}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]

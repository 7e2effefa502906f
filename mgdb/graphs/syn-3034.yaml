id: syn-3034
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.19440707947451033, volume: 0.10346139216432104,
  height: 0.8456394538868764}
- {id: 1, label: LEG_B, length: 0.21428284848637746, volume: 0.24077596044123242,
  height: 0.353460972017673}
- {id: 2, label: BODY, length: 0.07406556247710923, volume: 0.1875237732978319, height: 0.5830469644902635}
- {id: 3, label: HEAD, length: 0.07732421074093594, volume: 0.11715481171548119, height: 0.7725894481503942}
- {id: 4, label: LEG_A, length: 0.2455132193465566, volume: 0.2492202358311145, height: 0.22913829994164556}
- {id: 5, label: ARM_A, length: 0.19440707947451033, volume: 0.10186382655001901,
  height: 0.8456394538868764}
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

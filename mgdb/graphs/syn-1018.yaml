id: syn-1018
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.3151264842157157, volume: 0.2732463295269168, height: 0.27859381120250676}
- {id: 1, label: ARM_B, length: 0.09810552099653469, volume: 0.20074315751314123,
  height: 0.6885885885885886}
- {id: 2, label: HEAD_UPARM, length: 0.11243811884858675, volume: 0.17899220590900852,
  height: 0.891891891891892}
- {id: 3, label: LEG_A, length: 0.26237472051586924, volume: 0.2344571324995469, height: 0.451398767188241}
- {id: 4, label: ARM_A, length: 0.21195515542329363, volume: 0.11256117455138664,
  height: 0.8411138411138412}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

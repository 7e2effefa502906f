id: syn-1867
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.20963017372082837, volume: 0.10892646480534801,
  height: 0.7359307359307359}
- {id: 1, label: LEG_B, length: 0.31690627740532923, volume: 0.26179709005112073,
  height: 0.2643239113827349}
- {id: 2, label: ARM_A, length: 0.1018844021750166, volume: 0.21264254817145103, height: 0.6883116883116883}
- {id: 3, label: HEAD_UPARM, length: 0.09862216001186122, volume: 0.18216673220605584,
  height: 0.8961038961038961}
- {id: 4, label: LEG_A, length: 0.27295698668696455, volume: 0.23446716476602436,
  height: 0.45708639186900063}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

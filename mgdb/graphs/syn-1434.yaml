id: syn-1434
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1778906781619336, volume: 0.0976504142333288, height: 0.7895860008536064}
- {id: 1, label: LEG_B, length: 0.24193818225575656, volume: 0.23346462039929375,
  height: 0.24759669125866307}
- {id: 2, label: BODY, length: 0.07656038201301288, volume: 0.21146271900040742, height: 0.6270539906103286}
- {id: 3, label: HEAD, length: 0.08875198089284982, volume: 0.11829417357055548, height: 0.8794992175273866}
- {id: 4, label: LEG_A, length: 0.2369680985145135, volume: 0.24650278419122637, height: 0.2856380708493385}
- {id: 5, label: ARM_A, length: 0.1778906781619336, volume: 0.0926252886051881, height: 0.7895860008536064}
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

id: syn-0561
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.20666278964086063, volume: 0.21515948325140047,
  height: 0.46602316602316624}
- {id: 1, label: ARM_B, length: 0.18107330904892874, volume: 0.100948896764605, height: 0.8571428571428572}
- {id: 2, label: BODY, length: 0.07266171995879145, volume: 0.14233451469075112, height: 0.6940476190476191}
- {id: 3, label: LEG_A, length: 0.2769828909090911, volume: 0.3137075568766434, height: 0.3002801120448179}
- {id: 4, label: HEAD, length: 0.07777185798156146, volume: 0.1287298502343661, height: 0.8990476190476191}
- {id: 5, label: ARM_A, length: 0.18484743246076663, volume: 0.09911969818223391,
  height: 0.8571428571428572}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]

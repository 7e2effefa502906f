id: syn-0951
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.19281902754888577, volume: 0.11263518860458983,
  height: 0.8205652025876744}
- {id: 1, label: LEG_B, length: 0.21737973492467025, volume: 0.23186494328673174,
  height: 0.34124011652101544}
- {id: 2, label: BODY, length: 0.07716213850694391, volume: 0.17638266068759345, height: 0.5620474406991259}
- {id: 3, label: HEAD, length: 0.07856641948413504, volume: 0.11879011694363845, height: 0.7464887640449437}
- {id: 4, label: LEG_A, length: 0.23802447515144667, volume: 0.25164864151938804,
  height: 0.22605076987099446}
- {id: 5, label: ARM_A, length: 0.19604820438391846, volume: 0.10867844895805856,
  height: 0.8205652025876744}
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

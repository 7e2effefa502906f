id: syn-1416
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23508490339300114, volume: 0.22588798722894773,
  height: 0.2588558532038072}
- {id: 1, label: BODY, length: 0.09546451882044667, volume: 0.23480111746707463, height: 0.6398265353961556}
- {id: 2, label: ARM_B, length: 0.18252605118996312, volume: 0.10456299055474258,
  height: 0.8467587265055619}
- {id: 3, label: LEG_A, length: 0.25539797723626884, volume: 0.24065451642942665,
  height: 0.2443666397342669}
- {id: 4, label: HEAD, length: 0.07043901680600151, volume: 0.10589330850073168, height: 0.8592989289191819}
- {id: 5, label: ARM_A, length: 0.16108753255431876, volume: 0.08820007981907675,
  height: 0.7091139240506329}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]

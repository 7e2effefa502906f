id: syn-0877
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14759374731675812, volume: 0.10658996700786737,
  height: 0.6720238095238095}
- {id: 1, label: LEG_B, length: 0.276944797559601, volume: 0.2431266390322308, height: 0.26678004535147387}
- {id: 2, label: LOWBODY, length: 0.07085385724378845, volume: 0.1490567633871923,
  height: 0.6636054421768708}
- {id: 3, label: BODY, length: 0.023791647919312885, volume: 0.02377125454699264,
  height: 0.7785714285714285}
- {id: 4, label: HEAD_UPARM, length: 0.07992904203856786, volume: 0.15540140428051774,
  height: 0.9}
- {id: 5, label: LEG_A, length: 0.2548266788371554, volume: 0.23153709500042297, height: 0.27224157955865275}
- {id: 6, label: ARM_A, length: 0.14606022908481633, volume: 0.09051687674477625,
  height: 0.7155844155844155}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]

id: syn-2140
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.21144293576587495, volume: 0.11440422322775266,
  height: 0.7605042016806723}
- {id: 1, label: LEG_A, length: 0.21204075561784516, volume: 0.202790346907994, height: 0.24684873949579836}
- {id: 2, label: BODY_LEGS, length: 0.23325518497088757, volume: 0.34977375565610863,
  height: 0.2811224489795918}
- {id: 3, label: BODY, length: 0.05921058823687406, volume: 0.10852187028657617, height: 0.5892857142857143}
- {id: 4, label: UNLABELED, length: 0.013517968946408098, volume: 0.005731523378582203,
  height: 0.6964285714285715}
- {id: 5, label: HEAD, length: 0.09930388145399946, volume: 0.1235294117647059, height: 0.8571428571428573}
- {id: 6, label: ARM_A, length: 0.17122868500811073, volume: 0.09524886877828055,
  height: 0.8729395604395606}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]

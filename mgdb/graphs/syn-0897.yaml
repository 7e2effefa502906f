id: syn-0897
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19196075522642045, volume: 0.1205059343324959, height: 0.6103565365025466}
- {id: 1, label: BODY_LEGS, length: 0.11914727624334087, volume: 0.29455081001472755,
  height: 0.5982456140350878}
- {id: 2, label: UNLABELED, length: 0.014873826487193579, volume: 0.007710300615091398,
  height: 0.739766081871345}
- {id: 3, label: HEAD, length: 0.06566221670789886, volume: 0.1171272632764446, height: 0.8351608187134503}
- {id: 4, label: LEG_B, length: 0.21764183207300197, volume: 0.186606601403448, height: 0.21266306792622583}
- {id: 5, label: ARM_A, length: 0.1807708158456267, volume: 0.08793208004851427, height: 0.8880012531328316}
- {id: 6, label: LEG_A, length: 0.20994327741651744, volume: 0.18556701030927836,
  height: 0.23038499025341125}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]

id: syn-2957
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25149990010656137, volume: 0.23305760036427106,
  height: 0.2774358974358974}
- {id: 1, label: ARM_A, length: 0.19493497088933837, volume: 0.11482127950216285,
  height: 0.7938034188034186}
- {id: 2, label: BODY, length: 0.08040238404600293, volume: 0.17940350610912953, height: 0.6858974358974359}
- {id: 3, label: LEG_A, length: 0.2518955530513962, volume: 0.2482355619640282, height: 0.301025641025641}
- {id: 4, label: ARM_A, length: 0.0454499685246519, volume: 0.07118463990286104, height: 0.8397435897435898}
- {id: 5, label: HEAD, length: 0.046563935383618506, volume: 0.09638005615845792,
  height: 0.9487179487179487}
- {id: 6, label: ARM_B, length: 0.1292532879984307, volume: 0.05691735599908932, height: 0.8605128205128204}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]

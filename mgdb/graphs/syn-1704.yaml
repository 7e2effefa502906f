id: syn-1704
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1545749187038668, volume: 0.10082404265632573, height: 0.8691756272401432}
- {id: 1, label: BODY, length: 0.0794895122981617, volume: 0.18468250121182744, height: 0.701388888888889}
- {id: 2, label: LEG_B, length: 0.24522375456290735, volume: 0.24643722733882698,
  height: 0.3049382716049383}
- {id: 3, label: UNLABELED, length: 0.011864781710465937, volume: 0.009500727096461464,
  height: 0.8194444444444444}
- {id: 4, label: HEAD, length: 0.06597601910424955, volume: 0.11691711100339312, height: 0.9166666666666667}
- {id: 5, label: LEG_A, length: 0.23478415069871536, volume: 0.24226854095976733,
  height: 0.2798463356973995}
- {id: 6, label: ARM_A, length: 0.16736869220109196, volume: 0.09675230247212797,
  height: 0.8851010101010102}
- {id: 7, label: UNLABELED, length: 0.017392889932654206, volume: 0.0006786233640329617,
  height: 0.8819444444444445}
- {id: 8, label: UNLABELED, length: 0.023325280787887166, volume: 0.0019389238972370338,
  height: 0.9055555555555557}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
- [6, 7]
- [6, 8]
- [7, 8]

id: syn-4240
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 300
nodes:
- {id: 0, label: LEG_B, length: 0.22140878381428236, volume: 0.24479589078129224,
  height: 0.3718146718146717}
- {id: 1, label: LEG_A, length: 0.2238760367623678, volume: 0.23384698567180318, height: 0.24529616724738676}
- {id: 2, label: BODY, length: 0.08311006203579338, volume: 0.20343336036766696, height: 0.6370535714285714}
- {id: 3, label: HEAD, length: 0.08160498938601776, volume: 0.1177345228440119, height: 0.8915178571428571}
- {id: 4, label: ARM_A, length: 0.18972164822372364, volume: 0.09191673425250069,
  height: 0.7457589285714286}
- {id: 5, label: ARM_B, length: 0.17621889606911192, volume: 0.10746147607461476,
  height: 0.811443932411674}
- {id: 6, label: UNLABELED, length: 0.0240595837087031, volume: 0.0008110300081103001,
  height: 0.8059523809523811}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]

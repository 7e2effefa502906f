id: syn-2978
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17595571513375266, volume: 0.08823970037453184,
  height: 0.9154589371980673}
- {id: 1, label: HEAD, length: 0.06968623383900432, volume: 0.10823970037453186, height: 0.8762077294685989}
- {id: 2, label: LOWBODY, length: 0.06126708557752525, volume: 0.15310861423220976,
  height: 0.6304347826086957}
- {id: 3, label: LEG_B, length: 0.22012269086269742, volume: 0.27932584269662925,
  height: 0.30538302277432716}
- {id: 4, label: UNLABELED, length: 0.013326724582845461, volume: 0.005093632958801499,
  height: 0.7407407407407407}
- {id: 5, label: BODY, length: 0.07717308181385218, volume: 0.028314606741573038,
  height: 0.7584541062801933}
- {id: 6, label: LEG_A, length: 0.2063772928942942, volume: 0.260749063670412, height: 0.2585638998682477}
- {id: 7, label: ARM_A, length: 0.17609117529602852, volume: 0.07692883895131086,
  height: 0.8747987117552335}
edges:
- [0, 1]
- [0, 4]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]

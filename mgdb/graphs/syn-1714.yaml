id: syn-1714
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2337085990090325, volume: 0.2276257396449704, height: 0.20403780068728525}
- {id: 1, label: LOWBODY, length: 0.08815065188145425, volume: 0.23086168639053256,
  height: 0.5360824742268041}
- {id: 2, label: ARM_B, length: 0.17929783258597062, volume: 0.09319526627218937,
  height: 0.8144329896907215}
- {id: 3, label: LEG_A, length: 0.24588202244928603, volume: 0.24380547337278108,
  height: 0.2328959700093721}
- {id: 4, label: BODY, length: 0.030947565122623946, volume: 0.04715236686390532,
  height: 0.6483390607101948}
- {id: 5, label: HEAD, length: 0.056898206871086585, volume: 0.0893121301775148, height: 0.7261168384879725}
- {id: 6, label: ARM_A, length: 0.16511512208054596, volume: 0.06804733727810651,
  height: 0.7578465063001144}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]

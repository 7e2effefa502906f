id: syn-4572
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1095
nodes:
- {id: 0, label: HEAD, length: 0.09475088346941073, volume: 0.12773626373626373, height: 0.7836934156378601}
- {id: 1, label: ARM_A, length: 0.1532740476507995, volume: 0.11340659340659338, height: 0.6009876543209876}
- {id: 2, label: LOWBODY, length: 0.08571240344383302, volume: 0.24395604395604395,
  height: 0.5493827160493827}
- {id: 3, label: BODY, length: 0.01701709047067843, volume: 0.016791208791208788,
  height: 0.6694101508916324}
- {id: 4, label: LEG_A, length: 0.21467177550545297, volume: 0.19156043956043953,
  height: 0.21082621082621086}
- {id: 5, label: ARM_B, length: 0.17909808529210428, volume: 0.09265934065934066,
  height: 0.8352385307117819}
- {id: 6, label: LEG_B, length: 0.2265668876944951, volume: 0.21309890109890106, height: 0.20617283950617288}
- {id: 7, label: UNLABELED, length: 0.028908826473226092, volume: 0.0007912087912087911,
  height: 0.9851851851851852}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
- [5, 7]

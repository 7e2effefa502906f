id: syn-2627
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 1
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23746109624238673, volume: 0.20418006430868166,
  height: 0.2778730703259004}
- {id: 1, label: ARM_B, length: 0.17729159439353392, volume: 0.1562700964630225, height: 0.7644751082251082}
- {id: 2, label: UNLABELED, length: 0.010627495408708177, volume: 0.007717041800643087,
  height: 0.6147186147186147}
- {id: 3, label: LOWBODY, length: 0.07749287526400692, volume: 0.15434083601286175,
  height: 0.7148629148629148}
- {id: 4, label: HEAD, length: 0.07390589706815515, volume: 0.11650589496248659, height: 0.9376623376623378}
- {id: 5, label: BODY, length: 0.015228521770480993, volume: 0.023151125401929262,
  height: 0.8365800865800865}
- {id: 6, label: UNLABELED, length: 0.01334917737519968, volume: 0.00964630225080386,
  height: 0.6132756132756132}
- {id: 7, label: ARM_A, length: 0.17791452825439233, volume: 0.12679528403001072,
  height: 0.7908549783549782}
- {id: 8, label: LEG_A, length: 0.2167288142231361, volume: 0.20139335476956055, height: 0.2926587301587302}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 7]
- [6, 8]
- [7, 8]

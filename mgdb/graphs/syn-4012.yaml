id: syn-4012
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 630
nodes:
- {id: 0, label: LOWBODY, length: 0.09678993533568744, volume: 0.28878188443519004,
  height: 0.7260504201680672}
- {id: 1, label: LEG_A, length: 0.2582798532569551, volume: 0.2099167100468506, height: 0.2947204968944099}
- {id: 2, label: LEG_B, length: 0.21191161004218942, volume: 0.18922436231129622,
  height: 0.39047619047619053}
- {id: 3, label: ARM_B, length: 0.17415457750378285, volume: 0.09890681936491412,
  height: 0.762962962962963}
- {id: 4, label: BODY, length: 0.018739502391326573, volume: 0.01067152524726705,
  height: 0.8444444444444446}
- {id: 5, label: ARM_A, length: 0.16780022446856813, volume: 0.09435190005205624,
  height: 0.7673721340388009}
- {id: 6, label: HEAD, length: 0.07232429700149044, volume: 0.10814679854242583, height: 0.927777777777778}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]

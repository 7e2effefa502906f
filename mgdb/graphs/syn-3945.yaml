id: syn-3945
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3240
nodes:
- {id: 0, label: LEG_B, length: 0.25841197770646923, volume: 0.24221776887107546,
  height: 0.32226562499999994}
- {id: 1, label: LEG_A, length: 0.23287867497165915, volume: 0.25611222444889775,
  height: 0.4794407894736841}
- {id: 2, label: BODY, length: 0.07189298095908965, volume: 0.15150300601202404, height: 0.7441406250000001}
- {id: 3, label: ARM_B, length: 0.1499131785133767, volume: 0.10581162324649299, height: 0.7487571022727271}
- {id: 4, label: HEAD, length: 0.1021507261861473, volume: 0.1462925851703407, height: 0.933837890625}
- {id: 5, label: ARM_A, length: 0.18475246166325796, volume: 0.098062792251169, height: 0.8381510416666667}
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

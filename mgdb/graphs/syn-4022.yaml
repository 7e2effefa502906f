id: syn-4022
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 930
nodes:
- {id: 0, label: BODY_LEGS, length: 0.21474043172322096, volume: 0.4950568462679189,
  height: 0.6664456233421749}
- {id: 1, label: BODY_LEGS, length: 0.3055365804440749, volume: 0.18821057834898663,
  height: 0.20192307692307693}
- {id: 2, label: ARM_B, length: 0.19727294632075107, volume: 0.10504201680672269,
  height: 0.7486263736263735}
- {id: 3, label: BODY, length: 0.023985063669456352, volume: 0.020390509144834403,
  height: 0.8894230769230768}
- {id: 4, label: HEAD, length: 0.08414546464340383, volume: 0.09466139396935243, height: 0.9294871794871795}
- {id: 5, label: ARM_A, length: 0.17431951319909306, volume: 0.09663865546218486,
  height: 0.714046822742475}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]

id: syn-4526
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 195
nodes:
- {id: 0, label: LEG_B, length: 0.27547214436280326, volume: 0.15712383488681758,
  height: 0.20540540540540542}
- {id: 1, label: LEG_A, length: 0.2635518598668775, volume: 0.13936972924988905, height: 0.20190476190476195}
- {id: 2, label: BODY_LEGS, length: 0.2046821652263536, volume: 0.42698624056813145,
  height: 0.6066666666666666}
- {id: 3, label: ARM_A, length: 0.1300688583177316, volume: 0.08202396804260986, height: 0.7137254901960784}
- {id: 4, label: HEAD_UPARM, length: 0.12622497222623405, volume: 0.19449622725255217,
  height: 0.8933333333333334}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]

id: syn-4017
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 960
nodes:
- {id: 0, label: LEG_B, length: 0.24288313018150978, volume: 0.2584344579277237, height: 0.33043478260869563}
- {id: 1, label: LOWBODY, length: 0.0494442288897581, volume: 0.11841578877183624,
  height: 0.7166666666666666}
- {id: 2, label: LEG_A, length: 0.2353292522458437, volume: 0.27083611148153086, height: 0.37935222672064767}
- {id: 3, label: ARM_B, length: 0.1754150687507467, volume: 0.12294972663021736, height: 0.7595048629531389}
- {id: 4, label: BODY, length: 0.028345124616136183, volume: 0.03693825843445793,
  height: 0.8061538461538461}
- {id: 5, label: HEAD, length: 0.07281500980078365, volume: 0.11788238431790905, height: 0.922144522144522}
- {id: 6, label: ARM_A, length: 0.15954667797527536, volume: 0.07294305907454326,
  height: 0.6789743589743589}
- {id: 7, label: UNLABELED, length: 0.021308328921983002, volume: 0.0008001066808907855,
  height: 0.6384615384615384}
- {id: 8, label: UNLABELED, length: 0.014913178617963421, volume: 0.0008001066808907855,
  height: 0.6615384615384615}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]

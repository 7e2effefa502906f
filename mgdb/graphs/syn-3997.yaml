id: syn-3997
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 180
nodes:
- {id: 0, label: LEG_A, length: 0.2637071206739945, volume: 0.14040963545021254, height: 0.19899999999999998}
- {id: 1, label: HEAD_UPARM, length: 0.09683528299220852, volume: 0.17686461419554297,
  height: 0.913015873015873}
- {id: 2, label: ARM_A, length: 0.20724483165581342, volume: 0.1067886126497488, height: 0.768034188034188}
- {id: 3, label: BODY_LEGS, length: 0.1787799738726674, volume: 0.43076130361973464,
  height: 0.6336507936507937}
- {id: 4, label: LEG_B, length: 0.2534327908053162, volume: 0.14517583408476104, height: 0.2262962962962963}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]

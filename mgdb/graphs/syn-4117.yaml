id: syn-4117
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1050
nodes:
- {id: 0, label: ARM_B, length: 0.1394256569525039, volume: 0.09580291970802919, height: 0.6351351351351351}
- {id: 1, label: BODY, length: 0.02743102602864833, volume: 0.02867570385818561, height: 0.7567567567567567}
- {id: 2, label: HEAD, length: 0.0896382003423773, volume: 0.1470281543274244, height: 0.891891891891892}
- {id: 3, label: LOWBODY, length: 0.1056042191896781, volume: 0.2420490093847758,
  height: 0.6148648648648649}
- {id: 4, label: LEG_B, length: 0.24539451674469465, volume: 0.19473409801876954,
  height: 0.23302570863546476}
- {id: 5, label: ARM_A, length: 0.15338308542258305, volume: 0.095281543274244, height: 0.6221846846846847}
- {id: 6, label: LEG_A, length: 0.23912329531951462, volume: 0.19642857142857142,
  height: 0.2779401022644265}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]

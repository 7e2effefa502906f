id: syn-4066
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2250
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2250
nodes:
- {id: 0, label: ARM_B, length: 0.17369384885540837, volume: 0.08967112024665981,
  height: 0.8050239234449761}
- {id: 1, label: LEG_B, length: 0.20670578475768359, volume: 0.17484583761562178,
  height: 0.22697368421052633}
- {id: 2, label: BODY_LEGS, length: 0.14470030294481687, volume: 0.3647225077081192,
  height: 0.5372807017543859}
- {id: 3, label: HEAD, length: 0.07295789008713521, volume: 0.10829907502569372, height: 0.7951127819548871}
- {id: 4, label: LEG_A, length: 0.21400232440056383, volume: 0.16752312435765673,
  height: 0.21929824561403505}
- {id: 5, label: ARM_A, length: 0.1879398489543921, volume: 0.0949383350462487, height: 0.8254643962848298}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

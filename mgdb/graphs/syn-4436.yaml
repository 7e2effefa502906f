id: syn-4436
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2700
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2700
nodes:
- {id: 0, label: ARM_A, length: 0.13237338109957633, volume: 0.10500316656111462,
  height: 0.7169731557810187}
- {id: 1, label: LEG_A, length: 0.2291492395901457, volume: 0.14667511082963902, height: 0.20655595354390535}
- {id: 2, label: BODY_LEGS, length: 0.15190553478203297, volume: 0.3739075364154529,
  height: 0.5843373493975904}
- {id: 3, label: BODY, length: 0.03401263187165736, volume: 0.05319822672577581, height: 0.7718875502008034}
- {id: 4, label: LEG_B, length: 0.21953450660648505, volume: 0.1475617479417353, height: 0.20048615514690338}
- {id: 5, label: HEAD, length: 0.07135405008795705, volume: 0.10728309056364788, height: 0.8731593038821954}
- {id: 6, label: ARM_B, length: 0.16167065596214542, volume: 0.06637112096263457,
  height: 0.884924312635156}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]

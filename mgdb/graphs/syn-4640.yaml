id: syn-4640
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 825
nodes:
- {id: 0, label: BODY_LEGS, length: 0.4362788876775643, volume: 0.6247171326374187,
  height: 0.4175974916715658}
- {id: 1, label: ARM_B, length: 0.19674000811020337, volume: 0.10504416380757717,
  height: 0.7070899470899472}
- {id: 2, label: BODY, length: 0.04207878281446168, volume: 0.0295642017665523, height: 0.8433862433862432}
- {id: 3, label: HEAD, length: 0.11755330697769743, volume: 0.14475509161252645, height: 0.9280423280423279}
- {id: 4, label: ARM_A, length: 0.20734901442007322, volume: 0.09591941017592524,
  height: 0.6739926739926739}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]

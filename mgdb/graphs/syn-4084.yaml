id: syn-4084
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 150
nodes:
- {id: 0, label: ARM_A, length: 0.1899177062445814, volume: 0.1147284802708686, height: 0.7276462853385929}
- {id: 1, label: LEG_B, length: 0.2711770191998338, volume: 0.16720927204063027, height: 0.23054430949167792}
- {id: 2, label: BODY_ARM, length: 0.14346697721387558, volume: 0.36788644354733685,
  height: 0.6153846153846153}
- {id: 3, label: LEG_A, length: 0.26737575939550456, volume: 0.16395363979684852,
  height: 0.2135683760683761}
- {id: 4, label: HEAD_UPARM, length: 0.12806253794620467, volume: 0.18622216434431565,
  height: 0.8843904633378318}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

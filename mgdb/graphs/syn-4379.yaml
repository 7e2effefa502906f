id: syn-4379
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1260
nodes:
- {id: 0, label: ARM_A, length: 0.17859152634573625, volume: 0.09725585149313964,
  height: 0.8155802861685216}
- {id: 1, label: LEG_A, length: 0.2370603084510653, volume: 0.2380952380952381, height: 0.27774365274365265}
- {id: 2, label: BODY, length: 0.0855436299836198, volume: 0.21388216303470542, height: 0.688659247482777}
- {id: 3, label: UNLABELED, length: 0.014115947464072888, volume: 0.005918751681463546,
  height: 0.8108108108108107}
- {id: 4, label: HEAD, length: 0.06828197900798852, volume: 0.11864406779661019, height: 0.9121621621621621}
- {id: 5, label: LEG_B, length: 0.2333642576158839, volume: 0.23997847726661287, height: 0.2718718718718718}
- {id: 6, label: ARM_B, length: 0.1830423511316333, volume: 0.08622545063223029, height: 0.7888513513513513}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]

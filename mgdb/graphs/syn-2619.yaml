id: syn-2619
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 1
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.024840829242258056, volume: 0.0013642564802182813,
  height: 0.575609756097561}
- {id: 1, label: ARM_B, length: 0.17807082378782157, volume: 0.10924546122363314,
  height: 0.74682418699187}
- {id: 2, label: LEG_B, length: 0.2536866242987912, volume: 0.23549165704690944, height: 0.27634459036898057}
- {id: 3, label: BODY, length: 0.04165690833502068, volume: 0.07083639416517998, height: 0.7398373983739838}
- {id: 4, label: HEAD, length: 0.08155625215662934, volume: 0.10788120474341485, height: 0.9075203252032521}
- {id: 5, label: LOWBODY, length: 0.04233581466959336, volume: 0.09875118060656941,
  height: 0.6402439024390244}
- {id: 6, label: LEG_A, length: 0.23373592754175626, volume: 0.25081330674782243,
  height: 0.3357530003871468}
- {id: 7, label: ARM_A, length: 0.14411681996812953, volume: 0.1256165389862525, height: 0.7704065040650406}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 7]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 7]

id: syn-4200
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 660
nodes:
- {id: 0, label: ARM_A, length: 0.15825912792213165, volume: 0.09310165975103735,
  height: 0.7564102564102564}
- {id: 1, label: BODY, length: 0.015439005977497311, volume: 0.014522821576763486,
  height: 0.8055555555555556}
- {id: 2, label: HEAD, length: 0.07369488773275541, volume: 0.10282676348547717, height: 0.9097222222222223}
- {id: 3, label: LOWBODY, length: 0.10228212117235082, volume: 0.2568724066390041,
  height: 0.6597222222222222}
- {id: 4, label: ARM_B, length: 0.15911819887460457, volume: 0.09776970954356846,
  height: 0.7291666666666667}
- {id: 5, label: LEG_A, length: 0.25360157426882923, volume: 0.21187759336099585,
  height: 0.2571059431524547}
- {id: 6, label: LEG_B, length: 0.2376050840518309, volume: 0.22302904564315354, height: 0.2842140921409214}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]

id: syn-4685
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_B, length: 0.1971453459731409, volume: 0.13161346742457367, height: 0.7293952180028127}
- {id: 1, label: LEG_B, length: 0.193032667191968, volume: 0.10209881941407958, height: 0.16195085629188383}
- {id: 2, label: HEAD_UPARM, length: 0.101556059926605, volume: 0.1614924938055677,
  height: 0.9040084388185653}
- {id: 3, label: BODY_LEGS, length: 0.19666862698100973, volume: 0.4269056988777146,
  height: 0.5702595576013296}
- {id: 4, label: LEG_A, length: 0.17749528824228897, volume: 0.08963707914298207,
  height: 0.19860323003055436}
- {id: 5, label: ARM_A, length: 0.13410201168498745, volume: 0.08825244133508235,
  height: 0.7192982456140351}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]

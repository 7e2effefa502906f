id: syn-4365
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 840
nodes:
- {id: 0, label: ARM_A, length: 0.1710047949523046, volume: 0.09224206878165822, height: 0.8069783834586466}
- {id: 1, label: HEAD, length: 0.09310008071297991, volume: 0.13329778725673153, height: 0.894156346749226}
- {id: 2, label: ARM_B, length: 0.15045893448064374, volume: 0.09904025593175153,
  height: 0.8027534113060426}
- {id: 3, label: LEG_A, length: 0.24760294341000907, volume: 0.25299920021327643,
  height: 0.28546910755148736}
- {id: 4, label: LEG_B, length: 0.25417471767544014, volume: 0.24420154625433216,
  height: 0.2598684210526316}
- {id: 5, label: BODY, length: 0.08365852876862236, volume: 0.17821914156225008, height: 0.6655016447368421}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]

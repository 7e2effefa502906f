id: syn-4034
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1470
nodes:
- {id: 0, label: ARM_B, length: 0.16466409495023984, volume: 0.09760185662712739,
  height: 0.849078341013825}
- {id: 1, label: BODY, length: 0.018078446134941785, volume: 0.01289324394017535,
  height: 0.7777777777777778}
- {id: 2, label: HEAD, length: 0.08339203787971583, volume: 0.1092057761732852, height: 0.900537634408602}
- {id: 3, label: LOWBODY, length: 0.07180331030866938, volume: 0.17573491490459, height: 0.6524577572964668}
- {id: 4, label: LEG_B, length: 0.2599634073386415, volume: 0.26701908200103147, height: 0.28677908113391976}
- {id: 5, label: ARM_A, length: 0.15756448971513773, volume: 0.08483754512635379,
  height: 0.735663082437276}
- {id: 6, label: LEG_A, length: 0.24453421367265385, volume: 0.25270758122743686,
  height: 0.28814644137224776}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]

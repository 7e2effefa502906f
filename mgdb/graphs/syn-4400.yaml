id: syn-4400
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1890
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1890
nodes:
- {id: 0, label: LEG_B, length: 0.2798555030228323, volume: 0.24730035995200644, height: 0.27559614408929467}
- {id: 1, label: ARM_B, length: 0.14384258117906837, volume: 0.08225569924010134,
  height: 0.8389373183893732}
- {id: 2, label: HEAD, length: 0.07930517939330652, volume: 0.13491534462071725, height: 0.9171057253249034}
- {id: 3, label: LOWBODY, length: 0.07073297586918027, volume: 0.1665111318490868,
  height: 0.677429876060013}
- {id: 4, label: BODY, length: 0.028721657341610057, volume: 0.02239701373150247,
  height: 0.7954337899543379}
- {id: 5, label: LEG_A, length: 0.2673360162807507, volume: 0.24476736435141988, height: 0.27590055809233877}
- {id: 6, label: ARM_A, length: 0.13020608691325192, volume: 0.101853086255166, height: 0.7397260273972605}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]

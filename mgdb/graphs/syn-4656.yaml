id: syn-4656
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 825
nodes:
- {id: 0, label: ARM_B, length: 0.160993757725514, volume: 0.09968731387730793, height: 0.7929539295392953}
- {id: 1, label: LOWBODY, length: 0.11674378702417947, volume: 0.30375223347230496,
  height: 0.6344998232591023}
- {id: 2, label: LEG_B, length: 0.21829206175008292, volume: 0.18180464562239435,
  height: 0.23946784922394684}
- {id: 3, label: BODY, length: 0.017113849932570063, volume: 0.014070875521143542,
  height: 0.7940379403794038}
- {id: 4, label: HEAD, length: 0.07243319676512455, volume: 0.11465157832042885, height: 0.9082825203252034}
- {id: 5, label: LEG_A, length: 0.22409582671192216, volume: 0.18962179868969628,
  height: 0.2505807200929152}
- {id: 6, label: ARM_A, length: 0.19032752009060694, volume: 0.09641155449672426,
  height: 0.8270615563298491}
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

id: syn-4409
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2160
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2160
nodes:
- {id: 0, label: LEG_A, length: 0.25469495766574113, volume: 0.2516242555495398, height: 0.26661036036036034}
- {id: 1, label: LEG_B, length: 0.24342062027169106, volume: 0.23010286951813755,
  height: 0.2776412776412776}
- {id: 2, label: LOWBODY, length: 0.07469295896045859, volume: 0.18516513264753656,
  height: 0.6627627627627627}
- {id: 3, label: ARM_A, length: 0.1661764229015979, volume: 0.1036816459122902, height: 0.884961884961885}
- {id: 4, label: BODY, length: 0.02744057127200113, volume: 0.036004331348132114,
  height: 0.7894144144144144}
- {id: 5, label: HEAD, length: 0.0826272100512804, volume: 0.11843530048727667, height: 0.9054054054054055}
- {id: 6, label: ARM_B, length: 0.15094725887722976, volume: 0.07498646453708718,
  height: 0.6813063063063063}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]

id: syn-3813
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1890
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1890
nodes:
- {id: 0, label: ARM_A, length: 0.13343906332758276, volume: 0.08337615621788283,
  height: 0.7234126984126985}
- {id: 1, label: BODY, length: 0.01653947817576471, volume: 0.011819116135662897,
  height: 0.788888888888889}
- {id: 2, label: HEAD, length: 0.09284273107009104, volume: 0.1238437821171634, height: 0.9057291666666667}
- {id: 3, label: BODY_LEGS, length: 0.2025044586130292, volume: 0.4590184994861254,
  height: 0.5685049019607843}
- {id: 4, label: LEG_A, length: 0.20157441432670237, volume: 0.10174717368961973,
  height: 0.15872395833333333}
- {id: 5, label: ARM_B, length: 0.15927368324512176, volume: 0.11112538540596094,
  height: 0.7206521739130435}
- {id: 6, label: LEG_B, length: 0.19382617124170812, volume: 0.10906988694758478,
  height: 0.15911458333333336}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]

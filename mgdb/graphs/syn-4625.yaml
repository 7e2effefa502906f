id: syn-4625
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2625
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2625
nodes:
- {id: 0, label: LEG_B, length: 0.20315699034897264, volume: 0.1593778178539225, height: 0.2681017612524461}
- {id: 1, label: BODY_LEGS, length: 0.13381233489896918, volume: 0.358355876164713,
  height: 0.6956521739130432}
- {id: 2, label: LEG_A, length: 0.19172898090362392, volume: 0.14119326720769462,
  height: 0.31780821917808205}
- {id: 3, label: BODY, length: 0.01448627016280748, volume: 0.010895701833483621,
  height: 0.8356164383561644}
- {id: 4, label: ARM_A, length: 0.18257348827306377, volume: 0.11218815749924858,
  height: 0.787892178524083}
- {id: 5, label: ARM_B, length: 0.19265509196796526, volume: 0.09776074541629097,
  height: 0.7996086105675148}
- {id: 6, label: HEAD, length: 0.08158684344459757, volume: 0.12022843402464685, height: 0.9178082191780823}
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

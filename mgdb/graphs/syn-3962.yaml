id: syn-3962
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3750
nodes:
- {id: 0, label: LEG_B, length: 0.22435792360526968, volume: 0.23582858692704098,
  height: 0.23946784922394676}
- {id: 1, label: LEG_A, length: 0.24259980357415725, volume: 0.2492541361540548, height: 0.24416190970420343}
- {id: 2, label: BODY, length: 0.08500495764881816, volume: 0.1912123677786819, height: 0.586178861788618}
- {id: 3, label: ARM_B, length: 0.19047476182480175, volume: 0.09601301871440196,
  height: 0.8300304878048781}
- {id: 4, label: HEAD, length: 0.09798572202264853, volume: 0.13045836723623544, height: 0.8042362002567394}
- {id: 5, label: ARM_A, length: 0.15957683132430467, volume: 0.09723352318958503,
  height: 0.8057491289198608}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]

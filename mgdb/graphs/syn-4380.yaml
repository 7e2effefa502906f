id: syn-4380
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1290
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1290
nodes:
- {id: 0, label: ARM_A, length: 0.1635012130285298, volume: 0.10205183585313175, height: 0.8248275862068963}
- {id: 1, label: BODY, length: 0.08016816335516923, volume: 0.1941144708423326, height: 0.6802962962962962}
- {id: 2, label: HEAD, length: 0.0818027473637685, volume: 0.1197354211663067, height: 0.8991666666666666}
- {id: 3, label: LEG_A, length: 0.23589605589435916, volume: 0.24554535637149028,
  height: 0.27487922705313994}
- {id: 4, label: ARM_B, length: 0.1869281248317684, volume: 0.09327753779697624, height: 0.8662626262626264}
- {id: 5, label: LEG_B, length: 0.25170369552640504, volume: 0.2452753779697624, height: 0.2809876543209875}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]

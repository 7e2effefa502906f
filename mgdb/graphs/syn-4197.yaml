id: syn-4197
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 780
nodes:
- {id: 0, label: ARM_A, length: 0.15925518215523615, volume: 0.08302251692222683,
  height: 0.8597333333333333}
- {id: 1, label: HEAD, length: 0.08409642283195326, volume: 0.12377400193396879, height: 0.8991666666666666}
- {id: 2, label: BODY, length: 0.10613065513495606, volume: 0.22931344108302254, height: 0.6674509803921568}
- {id: 3, label: LEG_A, length: 0.2261896148882083, volume: 0.22254455035225862, height: 0.31964912280701746}
- {id: 4, label: ARM_B, length: 0.16676962429476563, volume: 0.09048211078878299,
  height: 0.8347619047619045}
- {id: 5, label: LEG_B, length: 0.25755850069488073, volume: 0.2508633789197403, height: 0.2802962962962963}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

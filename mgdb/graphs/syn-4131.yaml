id: syn-4131
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 360
nodes:
- {id: 0, label: LEG_A, length: 0.251413170027092, volume: 0.24993145050726628, height: 0.23751803751803746}
- {id: 1, label: ARM_A, length: 0.1712371524937924, volume: 0.10433232794077325, height: 0.8470418470418469}
- {id: 2, label: BODY, length: 0.07309835330447216, volume: 0.1831642445845901, height: 0.6112554112554113}
- {id: 3, label: LEG_B, length: 0.23378172759624113, volume: 0.2507540444200713, height: 0.24765931742675926}
- {id: 4, label: HEAD, length: 0.0822206637005712, volume: 0.12887304633945712, height: 0.8164502164502165}
- {id: 5, label: ARM_B, length: 0.18824893287783112, volume: 0.08294488620784207,
  height: 0.8620689655172413}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]

id: syn-4399
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1590
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1590
nodes:
- {id: 0, label: ARM_B, length: 0.20259364574990343, volume: 0.10493284799799173,
  height: 0.8860398860398859}
- {id: 1, label: BODY_LEGS, length: 0.1452483305217731, volume: 0.418099661102046,
  height: 0.6286472148541113}
- {id: 2, label: LEG_B, length: 0.19264576427946487, volume: 0.13781850131793652,
  height: 0.21829521829521822}
- {id: 3, label: LEG_A, length: 0.20496738512254853, volume: 0.14447094263838334,
  height: 0.20352564102564102}
- {id: 4, label: HEAD, length: 0.0686403034166303, volume: 0.10430525919417599, height: 0.9157509157509157}
- {id: 5, label: ARM_A, length: 0.16244931370963367, volume: 0.08974519894565082,
  height: 0.7672466422466424}
- {id: 6, label: UNLABELED, length: 0.02345525720004592, volume: 0.0006275888038157401,
  height: 0.6997863247863249}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
- [5, 6]

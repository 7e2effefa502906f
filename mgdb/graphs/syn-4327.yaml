id: syn-4327
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 570
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2969534184891181, volume: 0.1403831015481501,
  height: 0.12553086419753087}
- {id: 1, label: BODY_LEGS, length: 0.2661414313970043, volume: 0.5335869850432957,
  height: 0.5334472934472935}
- {id: 2, label: ARM_B, length: 0.21456940004826072, volume: 0.11650485436893204,
  height: 0.7415053763440859}
- {id: 3, label: HEAD_UPARM, length: 0.09952019301342645, volume: 0.13618472841773813,
  height: 0.9057777777777778}
- {id: 4, label: ARM_A, length: 0.1228155570521905, volume: 0.07334033062188403, height: 0.7045614035087722}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]

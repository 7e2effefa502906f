id: syn-3960
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3570
nodes:
- {id: 0, label: LEG_B, length: 0.20177084047982496, volume: 0.15424679487179488,
  height: 0.21963735887786517}
- {id: 1, label: BODY_LEGS, length: 0.1365353035239047, volume: 0.39302884615384615,
  height: 0.6143761301989149}
- {id: 2, label: ARM_B, length: 0.17593805139577015, volume: 0.10443376068376069,
  height: 0.7897100857492856}
- {id: 3, label: LEG_A, length: 0.19687432895476578, volume: 0.1423611111111111, height: 0.20447906523855885}
- {id: 4, label: HEAD, length: 0.08238504505549749, volume: 0.11164529914529915, height: 0.9042721518987341}
- {id: 5, label: ARM_A, length: 0.1728321680671855, volume: 0.09254807692307693, height: 0.8105630728939328}
- {id: 6, label: UNLABELED, length: 0.033664262523051505, volume: 0.0017361111111111112,
  height: 0.7383966244725737}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [4, 5]

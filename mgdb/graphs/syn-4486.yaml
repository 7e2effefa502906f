id: syn-4486
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 195
nodes:
- {id: 0, label: ARM_A, length: 0.16785126238986825, volume: 0.07663617795932867,
  height: 0.6909090909090909}
- {id: 1, label: BODY_LEGS, length: 0.17135406987494808, volume: 0.3664861024775775,
  height: 0.6571428571428573}
- {id: 2, label: HEAD_UPARM, length: 0.11390761679704436, volume: 0.22378119172364802,
  height: 0.9071428571428573}
- {id: 3, label: LEG_A, length: 0.2781090942075324, volume: 0.16170855163839803, height: 0.24324324324324323}
- {id: 4, label: LEG_B, length: 0.26877795673060695, volume: 0.1713879762010479, height: 0.24710424710424708}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

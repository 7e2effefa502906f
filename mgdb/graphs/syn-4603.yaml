id: syn-4603
topology: BODY_LEGS+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1365
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1365
nodes:
- {id: 0, label: LOWARM_A, length: 0.1208433808339752, volume: 0.10469128551501358,
  height: 0.6551470588235294}
- {id: 1, label: LEG_A, length: 0.27063341295546867, volume: 0.14110564569414874,
  height: 0.19676470588235295}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.16419278349335278, volume: 0.29990455913662734,
  height: 0.8570135746606334}
- {id: 3, label: BODY_LEGS, length: 0.1820415129952854, volume: 0.3261875045885031,
  height: 0.5729847494553377}
- {id: 4, label: LEG_B, length: 0.262288909721918, volume: 0.12811100506570738, height: 0.20241327300150827}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]

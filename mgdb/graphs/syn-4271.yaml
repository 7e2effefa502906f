id: syn-4271
topology: ARM*2+BODY_UPARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 540
nodes:
- {id: 0, label: LEG_B, length: 0.26456609194313085, volume: 0.23604925334031965,
  height: 0.264965546942291}
- {id: 1, label: ARM_B, length: 0.1280904886378005, volume: 0.1016505108724129, height: 0.585133744855967}
- {id: 2, label: BODY_UPARM, length: 0.11110503581295611, volume: 0.22779669897825522,
  height: 0.6939571150097464}
- {id: 3, label: LEG_A, length: 0.24542799289605258, volume: 0.22347393240765, height: 0.2917853751187084}
- {id: 4, label: HEAD, length: 0.08797476923313732, volume: 0.13335079905685096, height: 0.9097222222222221}
- {id: 5, label: ARM_A, length: 0.16283562147692257, volume: 0.07767880534451141,
  height: 0.6966666666666668}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]

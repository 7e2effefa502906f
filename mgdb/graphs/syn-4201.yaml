id: syn-4201
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 900
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.10654522267577189, volume: 0.16645391881542,
  height: 0.894736842105263}
- {id: 1, label: BODY_ARM, length: 0.1088043521091395, volume: 0.23385243809037531,
  height: 0.6842105263157895}
- {id: 2, label: ARM_A, length: 0.16028372716318098, volume: 0.10454429410262958,
  height: 0.6664759725400459}
- {id: 3, label: LEG_B, length: 0.3236057701760472, volume: 0.2711258616287976, height: 0.31207093821510284}
- {id: 4, label: LEG_A, length: 0.3007609278758604, volume: 0.22402348736277766, height: 0.2894736842105263}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

id: syn-4133
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 420
nodes:
- {id: 0, label: LEG_A, length: 0.23147753884115937, volume: 0.2439090052496971, height: 0.31846978557504874}
- {id: 1, label: ARM_A, length: 0.15577667477785337, volume: 0.0868219141203392, height: 0.7259615384615384}
- {id: 2, label: LOWBODY, length: 0.0929176718770147, volume: 0.2284291290887064,
  height: 0.6592078189300412}
- {id: 3, label: BODY, length: 0.017244216459038605, volume: 0.010634001884506663,
  height: 0.798611111111111}
- {id: 4, label: HEAD, length: 0.06931557039606734, volume: 0.10230179028132992, height: 0.9097222222222223}
- {id: 5, label: LEG_B, length: 0.2327044088024782, volume: 0.2358325481222237, height: 0.24514991181657836}
- {id: 6, label: ARM_B, length: 0.15933399938452927, volume: 0.08937945887737245,
  height: 0.7149216524216524}
- {id: 7, label: UNLABELED, length: 0.04122991946185927, volume: 0.002692152375824472,
  height: 0.6103395061728396}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]

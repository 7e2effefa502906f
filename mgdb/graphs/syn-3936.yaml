id: syn-3936
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2970
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2970
nodes:
- {id: 0, label: LEG_B, length: 0.2276964549181689, volume: 0.24517350157728707, height: 0.4024390243902438}
- {id: 1, label: LEG_A, length: 0.24873260432633665, volume: 0.21753943217665614,
  height: 0.34134615384615374}
- {id: 2, label: LOWBODY, length: 0.08763807439056398, volume: 0.20618296529968452,
  height: 0.8282051282051281}
- {id: 3, label: ARM_A, length: 0.174714852323919, volume: 0.1052365930599369, height: 0.7528490028490028}
- {id: 4, label: BODY, length: 0.015978886472567795, volume: 0.010347003154574132,
  height: 0.9038461538461537}
- {id: 5, label: ARM_B, length: 0.157386616425762, volume: 0.08605678233438485, height: 0.7585470085470085}
- {id: 6, label: HEAD, length: 0.08785251114268189, volume: 0.12946372239747633, height: 0.9591346153846154}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]

id: syn-4561
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 375
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.11473522478975456, volume: 0.18129496402877696,
  height: 0.9034926470588236}
- {id: 1, label: BODY_LEGS, length: 0.19352831522128958, volume: 0.47871349978840455,
  height: 0.5952380952380953}
- {id: 2, label: ARM_A, length: 0.19645872106938622, volume: 0.10300465509944985,
  height: 0.687363834422658}
- {id: 3, label: LEG_A, length: 0.14059104376380596, volume: 0.09183241641980533,
  height: 0.2428921568627451}
- {id: 4, label: LEG_B, length: 0.12187172338206162, volume: 0.08336859923825646,
  height: 0.2649942329873126}
- {id: 5, label: LEG_A, length: 0.1797596829953858, volume: 0.05696148963182395, height: 0.05058823529411767}
- {id: 6, label: UNLABELED, length: 0.053055288778316195, volume: 0.004824375793482861,
  height: 0.12683823529411767}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]

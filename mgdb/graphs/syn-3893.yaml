id: syn-3893
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1560
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1560
nodes:
- {id: 0, label: LOWARM_A, length: 0.10494117657666224, volume: 0.0601148691767709,
  height: 0.5961538461538461}
- {id: 1, label: BODY_UPARM, length: 0.06629497738597637, volume: 0.13848117421825143,
  height: 0.7504273504273503}
- {id: 2, label: LEG_B, length: 0.24148766430882265, volume: 0.1461391193363114, height: 0.19699812382739212}
- {id: 3, label: BODY_LEGS, length: 0.12415733274869965, volume: 0.2633056796426292,
  height: 0.5705128205128205}
- {id: 4, label: LEG_A, length: 0.22386690556265465, volume: 0.15047862156987873,
  height: 0.24283559577677222}
- {id: 5, label: HEAD_UPARM, length: 0.09346110307775266, volume: 0.15213784301212507,
  height: 0.9096866096866094}
- {id: 6, label: ARM_A, length: 0.14579084033943174, volume: 0.08934269304403318,
  height: 0.7088189588189587}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]

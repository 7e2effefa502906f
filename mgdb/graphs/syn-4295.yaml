id: syn-4295
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.2023302139506028, volume: 0.11685068349106205, height: 0.7456896551724139}
- {id: 1, label: BODY_LEGS, length: 0.15075252872023123, volume: 0.38209779179810727,
  height: 0.6180555555555556}
- {id: 2, label: BODY, length: 0.02387536671615604, volume: 0.017218717139852787,
  height: 0.798611111111111}
- {id: 3, label: HEAD_UPARM, length: 0.09728454254330345, volume: 0.14616193480546794,
  height: 0.9097222222222223}
- {id: 4, label: LEG_B, length: 0.21089777347452068, volume: 0.1335436382754995, height: 0.21720679012345676}
- {id: 5, label: ARM_A, length: 0.10121871960923987, volume: 0.06585173501577288,
  height: 0.7450980392156863}
- {id: 6, label: LEG_A, length: 0.2136408549859459, volume: 0.13827549947423767, height: 0.22460317460317467}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]

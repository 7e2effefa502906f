id: syn-4217
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_B, length: 0.2300456837757903, volume: 0.21317533129459737, height: 0.2407534246575342}
- {id: 1, label: BODY, length: 0.10219526801881335, volume: 0.27319062181447507, height: 0.636986301369863}
- {id: 2, label: LEG_A, length: 0.16652156039891822, volume: 0.19571865443425077,
  height: 0.4146469968387777}
- {id: 3, label: ARM_B, length: 0.19396912105677852, volume: 0.10193679918450561,
  height: 0.8257475327736044}
- {id: 4, label: UNLABELED, length: 0.014061102715412714, volume: 0.008792048929663608,
  height: 0.7838660578386606}
- {id: 5, label: ARM_A, length: 0.21594936792045052, volume: 0.10117227319062182,
  height: 0.7330724070450098}
- {id: 6, label: HEAD, length: 0.07725789611383647, volume: 0.10601427115188584, height: 0.9038051750380517}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]

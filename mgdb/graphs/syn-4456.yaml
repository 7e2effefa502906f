id: syn-4456
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.14550944149548825, volume: 0.10352560109629999,
  height: 0.7074404761904762}
- {id: 1, label: LEG_B, length: 0.1781156448314048, volume: 0.08135044225738135, height: 0.14051724137931032}
- {id: 2, label: HEAD, length: 0.11840716543470349, volume: 0.13629002117852249, height: 0.8988970588235295}
- {id: 3, label: BODY_LEGS, length: 0.22327521727453337, volume: 0.5037996760931855,
  height: 0.5380067567567568}
- {id: 4, label: LEG_A, length: 0.16771227446822487, volume: 0.07437398779120469,
  height: 0.15138888888888888}
- {id: 5, label: ARM_A, length: 0.1669802564956452, volume: 0.100660271583406, height: 0.7018229166666665}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]

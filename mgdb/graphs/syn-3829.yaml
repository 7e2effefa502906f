id: syn-3829
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2370
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2370
nodes:
- {id: 0, label: ARM_B, length: 0.12393206365508883, volume: 0.09147127029116207,
  height: 0.7207792207792206}
- {id: 1, label: HEAD, length: 0.11373334787606379, volume: 0.14467920639010565, height: 0.9017857142857142}
- {id: 2, label: LEG_B, length: 0.19786727185269493, volume: 0.10474104612213347,
  height: 0.15381493506493504}
- {id: 3, label: BODY_LEGS, length: 0.20549810388169967, volume: 0.45851584643133214,
  height: 0.5653170359052712}
- {id: 4, label: ARM_A, length: 0.15664043418939466, volume: 0.10693120329811905,
  height: 0.7375541125541125}
- {id: 5, label: LEG_A, length: 0.202328778545058, volume: 0.09366142746714765, height: 0.14876033057851237}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]

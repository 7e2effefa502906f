id: syn-4552
topology: BODY+BODY_ARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 375
nodes:
- {id: 0, label: LOWARM_A, length: 0.16824914426128765, volume: 0.10231457127827462,
  height: 0.6602898550724638}
- {id: 1, label: LEG_A, length: 0.20431664158004914, volume: 0.16263370156058218,
  height: 0.27554124172481664}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.1800831647093017, volume: 0.3289496756093285,
  height: 0.8115942028985507}
- {id: 3, label: LEG_A, length: 0.05576456713442854, volume: 0.1081009994739611, height: 0.5277777777777778}
- {id: 4, label: BODY, length: 0.02308942292765631, volume: 0.01560582149745748, height: 0.6014492753623188}
- {id: 5, label: LEG_B, length: 0.24966991444493788, volume: 0.15035945993336844,
  height: 0.21349973161567365}
- {id: 6, label: BODY_ARM, length: 0.11882714494233887, volume: 0.1320357706470279,
  height: 0.6413043478260869}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 6]

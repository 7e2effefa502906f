id: syn-4474
topology: BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2535
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2535
nodes:
- {id: 0, label: LOWARM_B, length: 0.1087230608797326, volume: 0.10611154210843891,
  height: 0.5963470319634703}
- {id: 1, label: LEG_A, length: 0.0806753750444644, volume: 0.05051288682010172, height: 0.5242839352428393}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.18902698970472845, volume: 0.34841823980691317,
  height: 0.8009132420091323}
- {id: 3, label: LEG_A, length: 0.24785521045399955, volume: 0.17515731402465304,
  height: 0.24116798846431145}
- {id: 4, label: BODY, length: 0.043933682752533114, volume: 0.06904577191621412,
  height: 0.5362035225048923}
- {id: 5, label: LOWARM_A, length: 0.0925010416082878, volume: 0.07947590724937506,
  height: 0.6164383561643835}
- {id: 6, label: LEG_B, length: 0.23728463955625406, volume: 0.17127833807430395,
  height: 0.23393045310853525}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]

id: syn-4232
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.18736346398418469, volume: 0.07540941982988447,
  height: 0.7220266040688575}
- {id: 1, label: HEAD, length: 0.09176437618454811, volume: 0.11044814015488129, height: 0.9007824726134587}
- {id: 2, label: BODY, length: 0.020701266995316325, volume: 0.020439253522914813,
  height: 0.7746478873239436}
- {id: 3, label: BODY_LEGS, length: 0.2216309569225154, volume: 0.5403072235622699,
  height: 0.5143606738470037}
- {id: 4, label: ARM_A, length: 0.18829405029458285, volume: 0.09407134695950234,
  height: 0.8331768388106418}
- {id: 5, label: LEG_B, length: 0.14250391398043816, volume: 0.07528246794464898,
  height: 0.1238262910798122}
- {id: 6, label: LEG_A, length: 0.14774197163841463, volume: 0.08404214802589818,
  height: 0.13636363636363633}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]

id: syn-4682
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.12331448183154532, volume: 0.08990524509438184,
  height: 0.887993862677407}
- {id: 1, label: LEG_B, length: 0.22727273782523486, volume: 0.22972468850257402,
  height: 0.27901966065176403}
- {id: 2, label: BODY, length: 0.09149045854688, volume: 0.2184585540550623, height: 0.6842105263157895}
- {id: 3, label: HEAD, length: 0.12290250449133062, volume: 0.1373573080653585, height: 0.926543920214806}
- {id: 4, label: LEG_A, length: 0.22418523936628432, volume: 0.22323360441692155,
  height: 0.27373417721518983}
- {id: 5, label: ARM_A, length: 0.16163084725796045, volume: 0.09132283817055882,
  height: 0.8550331525015071}
- {id: 6, label: UNLABELED, length: 0.027594894402190304, volume: 0.009251660076102366,
  height: 0.9120956399437414}
- {id: 7, label: UNLABELED, length: 0.02160883627857402, volume: 0.0007461016190405133,
  height: 0.9736286919831223}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 7]

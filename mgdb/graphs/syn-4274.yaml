id: syn-4274
topology: ARM*2+BODY+BODY_UPARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 630
nodes:
- {id: 0, label: LEG_B, length: 0.25229420233221195, volume: 0.2140728262278087, height: 0.3004938271604938}
- {id: 1, label: ARM_B, length: 0.11267980694193892, volume: 0.07826875728910199,
  height: 0.6408333333333333}
- {id: 2, label: BODY, length: 0.04457123763671661, volume: 0.09278216923675003, height: 0.5922222222222222}
- {id: 3, label: BODY_UPARM, length: 0.0773048345599691, volume: 0.1744201114422703,
  height: 0.7203418803418803}
- {id: 4, label: LEG_A, length: 0.2614930556112807, volume: 0.2232732927303356, height: 0.2607407407407407}
- {id: 5, label: HEAD, length: 0.09530252629640143, volume: 0.1372294933264222, height: 0.9060740740740741}
- {id: 6, label: ARM_A, length: 0.15635433662148135, volume: 0.07995334974731114,
  height: 0.7086868686868688}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]

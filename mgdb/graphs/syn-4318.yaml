id: syn-4318
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_B, length: 0.16726875488013798, volume: 0.11010671688637791,
  height: 0.6928767123287671}
- {id: 1, label: LEG_B, length: 0.23671129073119648, volume: 0.17664783427495293,
  height: 0.24178082191780823}
- {id: 2, label: HEAD_UPARM, length: 0.11799010117081549, volume: 0.15944758317639673,
  height: 0.8892022562449639}
- {id: 3, label: BODY_LEGS, length: 0.12030814227080704, volume: 0.29227871939736344,
  height: 0.6244292237442923}
- {id: 4, label: LEG_A, length: 0.24280995179955478, volume: 0.1815442561205273, height: 0.2358837287003007}
- {id: 5, label: ARM_A, length: 0.1149117591474883, volume: 0.07997489014438167, height: 0.6738964992389648}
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

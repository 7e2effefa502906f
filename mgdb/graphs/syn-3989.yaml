id: syn-3989
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_A, length: 0.17311982564872938, volume: 0.0876719372670009, height: 0.5962666666666665}
- {id: 1, label: BODY_ARM, length: 0.07790146483889311, volume: 0.15837511248232422,
  height: 0.6333333333333334}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.15564346549407418, volume: 0.2825555984059648,
  height: 0.8533333333333334}
- {id: 3, label: LEG_A, length: 0.2925993201042304, volume: 0.24039079573209926, height: 0.3073170731707317}
- {id: 4, label: LEG_B, length: 0.30073592391407283, volume: 0.23100655611261087,
  height: 0.26202898550724624}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

id: syn-4566
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 15
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09117919892295455, volume: 0.18994014115965335,
  height: 0.9219576719576719}
- {id: 1, label: ARM_A, length: 0.2264220012588962, volume: 0.12918788528544625, height: 0.679563492063492}
- {id: 2, label: BODY_ARM, length: 0.06873810289404082, volume: 0.10908603591530422,
  height: 0.7698412698412698}
- {id: 3, label: LEG_B, length: 0.2071318833985919, volume: 0.13401232913428035, height: 0.23809523809523808}
- {id: 4, label: LEG_A, length: 0.22693742347687512, volume: 0.1316894487626195, height: 0.21676587301587302}
- {id: 5, label: LOWARM_A, length: 0.0760345394129199, volume: 0.07495756276244081,
  height: 0.6851851851851851}
- {id: 6, label: BODY_LEGS, length: 0.10355685063572155, volume: 0.2311265969802555,
  height: 0.5793650793650793}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]

id: syn-4489
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2355
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2355
nodes:
- {id: 0, label: LEG_A, length: 0.2806611928143755, volume: 0.19181585677749358, height: 0.24257703081232496}
- {id: 1, label: BODY_LEGS, length: 0.13629084686380388, volume: 0.3018755328218244,
  height: 0.625}
- {id: 2, label: HEAD_UPARM, length: 0.128897414545711, volume: 0.20562659846547315,
  height: 0.8820645905420993}
- {id: 3, label: LEG_B, length: 0.26526590679964884, volume: 0.1815004262574595, height: 0.22350291467938532}
- {id: 4, label: ARM_A, length: 0.18888463897646066, volume: 0.11918158567774935,
  height: 0.7224556489262373}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

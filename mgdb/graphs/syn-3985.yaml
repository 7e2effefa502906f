id: syn-3985
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4470
nodes:
- {id: 0, label: LEG_B, length: 0.3011155856215644, volume: 0.22910059621971332, height: 0.30821917808219185}
- {id: 1, label: BODY_ARM, length: 0.08129085322977596, volume: 0.1680832170493467,
  height: 0.6643835616438356}
- {id: 2, label: LEG_A, length: 0.32665283427277536, volume: 0.24368895090701512,
  height: 0.28224885844748865}
- {id: 3, label: ARM_A, length: 0.1441639101910226, volume: 0.10300646961816567, height: 0.6588388780169602}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.14677681668486178, volume: 0.25612076620575924,
  height: 0.8698630136986302}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

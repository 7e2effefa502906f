id: syn-3888
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1500
nodes:
- {id: 0, label: LEG_B, length: 0.30675765278056955, volume: 0.22230642920298094,
  height: 0.2799647473560517}
- {id: 1, label: ARM_A, length: 0.16344523540617492, volume: 0.10332196539093093,
  height: 0.6568742655699178}
- {id: 2, label: BODY_ARM, length: 0.05730567060439138, volume: 0.11153214601490465,
  height: 0.6283783783783784}
- {id: 3, label: LEG_A, length: 0.3021657711073787, volume: 0.2431476569407604, height: 0.2714714714714714}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.17032567010148544, volume: 0.31969180245042317,
  height: 0.8502702702702702}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

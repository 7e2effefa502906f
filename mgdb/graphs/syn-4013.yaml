id: syn-4013
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_A, length: 0.19659809293873642, volume: 0.12011102699974767,
  height: 0.251392089093702}
- {id: 1, label: LEG_B, length: 0.19304302435733384, volume: 0.1329800656068635, height: 0.28473932676518887}
- {id: 2, label: UNLABELED, length: 0.01742487703543089, volume: 0.0018925056775170325,
  height: 0.014880952380952385}
- {id: 3, label: BODY_LEGS, length: 0.15996545154407762, volume: 0.4245521069896543,
  height: 0.741529304029304}
- {id: 4, label: ARM_B, length: 0.16964137069715618, volume: 0.10623265203128944,
  height: 0.7658730158730159}
- {id: 5, label: ARM_A, length: 0.18176090606309686, volume: 0.10408781226343679,
  height: 0.7818877551020409}
- {id: 6, label: HEAD, length: 0.08156627736416823, volume: 0.11014383043149131, height: 0.9426020408163267}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]

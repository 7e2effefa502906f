id: syn-4483
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1275
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1275
nodes:
- {id: 0, label: LEG_A, length: 0.28154135053129137, volume: 0.2515514378113801, height: 0.3337391774891775}
- {id: 1, label: LEG_B, length: 0.18093185314719884, volume: 0.22026046674241764,
  height: 0.47865353037766833}
- {id: 2, label: BODY, length: 0.08136138767835444, volume: 0.15951402849401275, height: 0.8146645021645021}
- {id: 3, label: ARM_B, length: 0.1742267798577246, volume: 0.11179092736648895, height: 0.7889285714285714}
- {id: 4, label: HEAD, length: 0.09643158735293623, volume: 0.1437811380124115, height: 0.9708333333333333}
- {id: 5, label: ARM_A, length: 0.1855070414324945, volume: 0.11310200157328905, height: 0.8957270408163265}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]

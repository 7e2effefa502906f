id: syn-4293
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_B, length: 0.030992700953744658, volume: 0.012013580569339252,
  height: 0.036036036036036036}
- {id: 1, label: LEG_A, length: 0.1800587286910774, volume: 0.1271872551580047, height: 0.25646614356291775}
- {id: 2, label: ARM_B, length: 0.15806556638280372, volume: 0.10655523635413945,
  height: 0.7864864864864866}
- {id: 3, label: LEG_A, length: 0.2510382859290385, volume: 0.1380255941499086, height: 0.19444444444444442}
- {id: 4, label: BODY_LEGS, length: 0.15502894434695044, volume: 0.3920083572734395,
  height: 0.6283783783783784}
- {id: 5, label: BODY, length: 0.022321707162352628, volume: 0.019717942021415514,
  height: 0.8119369369369369}
- {id: 6, label: HEAD, length: 0.08050213744057091, volume: 0.12992948550535388, height: 0.9182259182259181}
- {id: 7, label: ARM_A, length: 0.12199192909346164, volume: 0.07456254896839906,
  height: 0.7211711711711715}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]

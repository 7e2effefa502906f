id: syn-4082
topology: ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 90
nodes:
- {id: 0, label: LEG_B, length: 0.23907413573922198, volume: 0.12963917525773197,
  height: 0.1844155844155844}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.1327969129180373, volume: 0.24780927835051544,
  height: 0.8831168831168832}
- {id: 2, label: LEG_A, length: 0.26749317302669884, volume: 0.12152061855670103,
  height: 0.19999999999999998}
- {id: 3, label: BODY_LEGS, length: 0.19870035401009845, volume: 0.40850515463917525,
  height: 0.5844155844155844}
- {id: 4, label: ARM_A, length: 0.1619354243059435, volume: 0.09252577319587629, height: 0.6481137909709337}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]

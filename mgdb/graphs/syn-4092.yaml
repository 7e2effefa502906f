id: syn-4092
topology: ARM+BODY+BODY_ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 30
nodes:
- {id: 0, label: BODY_ARM, length: 0.15170714091532223, volume: 0.17445255474452553,
  height: 0.6857971014492753}
- {id: 1, label: BODY, length: 0.06723001714657897, volume: 0.08795620437956204, height: 0.6943589743589742}
- {id: 2, label: LEG_B, length: 0.1838975802992324, volume: 0.10231143552311435, height: 0.15708333333333335}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.0948224537733826, volume: 0.1878345498783455,
  height: 0.8991666666666666}
- {id: 4, label: UNLABELED, length: 0.015495900719776587, volume: 0.005717761557177616,
  height: 0.6}
- {id: 5, label: LEG_A, length: 0.17284859356167306, volume: 0.08442822384428222,
  height: 0.19897435897435897}
- {id: 6, label: ARM_A, length: 0.12402951286361155, volume: 0.09805352798053528,
  height: 0.7087830687830688}
- {id: 7, label: BODY_LEGS, length: 0.1019843170240939, volume: 0.20072992700729925,
  height: 0.46666666666666673}
- {id: 8, label: LOWBODY, length: 0.05771305978674866, volume: 0.05474452554744526,
  height: 0.5960493827160495}
- {id: 9, label: UNLABELED, length: 0.03027142390958, volume: 0.0037712895377128956,
  height: 0.5475555555555556}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 5]
- [2, 7]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 7]
- [6, 8]
- [6, 9]
- [7, 8]
- [8, 9]

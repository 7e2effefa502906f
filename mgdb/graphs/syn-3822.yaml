id: syn-3822
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2160
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2160
nodes:
- {id: 0, label: ARM_B, length: 0.12597539549602182, volume: 0.0977823887952276, height: 0.684593837535014}
- {id: 1, label: BODY, length: 0.024761349137152663, volume: 0.015302814161587344,
  height: 0.7999999999999999}
- {id: 2, label: BODY_LEGS, length: 0.19815964885558146, volume: 0.4125275580339775,
  height: 0.5789115646258505}
- {id: 3, label: LEG_B, length: 0.20931999172092022, volume: 0.11139929970172482,
  height: 0.17511520737327185}
- {id: 4, label: HEAD_UPARM, length: 0.09607637666480255, volume: 0.15743742705226302,
  height: 0.9135531135531136}
- {id: 5, label: LEG_A, length: 0.21952529800368295, volume: 0.10841654778887305,
  height: 0.1636363636363636}
- {id: 6, label: ARM_A, length: 0.12618194012183825, volume: 0.09713396446634678,
  height: 0.7120448179271709}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]

id: syn-3814
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1920
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1920
nodes:
- {id: 0, label: ARM_A, length: 0.12750608564923083, volume: 0.09763880025526483,
  height: 0.7200854700854701}
- {id: 1, label: LEG_A, length: 0.21453220370022252, volume: 0.1152520740268028, height: 0.1703296703296703}
- {id: 2, label: BODY_LEGS, length: 0.2101172160620425, volume: 0.4232291001914486,
  height: 0.5837339743589742}
- {id: 3, label: HEAD, length: 0.0977363876769614, volume: 0.15711550733886406, height: 0.9030448717948717}
- {id: 4, label: LEG_B, length: 0.2077171722761772, volume: 0.11742182514358647, height: 0.1753393665158371}
- {id: 5, label: ARM_B, length: 0.1423909346353656, volume: 0.08934269304403318, height: 0.7031039136302295}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

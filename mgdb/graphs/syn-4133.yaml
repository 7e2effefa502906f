id: syn-4133
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_A, length: 0.16261442381569352, volume: 0.07975539942753057,
  height: 0.870600414078675}
- {id: 1, label: BODY, length: 0.024639427676084225, volume: 0.02446005724694249,
  height: 0.8321256038647344}
- {id: 2, label: HEAD, length: 0.08106740686249705, volume: 0.10408534998698933, height: 0.9323671497584541}
- {id: 3, label: LEG_A, length: 0.1743809383825414, volume: 0.12138953942232629, height: 0.22446514837819181}
- {id: 4, label: LEG_B, length: 0.18803220179230426, volume: 0.11839708561020035,
  height: 0.1841787439613527}
- {id: 5, label: BODY_LEGS, length: 0.1758089675253062, volume: 0.4395003903200624,
  height: 0.60887457505815}
- {id: 6, label: ARM_B, length: 0.1934566339455733, volume: 0.11241217798594848, height: 0.7709478594036315}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]

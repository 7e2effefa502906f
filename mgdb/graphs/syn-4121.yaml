id: syn-4121
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 960
nodes:
- {id: 0, label: ARM_B, length: 0.1567590310280398, volume: 0.10607850859918602, height: 0.7189327485380117}
- {id: 1, label: HEAD, length: 0.09238057224580432, volume: 0.11868189575948535, height: 0.8941563467492262}
- {id: 2, label: BODY, length: 0.11627552274881872, volume: 0.29434160430615725, height: 0.6389802631578947}
- {id: 3, label: LEG_B, length: 0.22788838939580658, volume: 0.18563739004857555,
  height: 0.23504784688995217}
- {id: 4, label: ARM_A, length: 0.18313945060225584, volume: 0.09478797426808454,
  height: 0.7210753176043556}
- {id: 5, label: LEG_A, length: 0.22355703397927468, volume: 0.2004726270185112, height: 0.2738919667590026}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

id: syn-3903
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1980
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1980
nodes:
- {id: 0, label: ARM_A, length: 0.16118646100160888, volume: 0.08376534788540245,
  height: 0.8314132104454683}
- {id: 1, label: BODY, length: 0.01505414525080338, volume: 0.014733969986357436,
  height: 0.6772486772486773}
- {id: 2, label: HEAD_UPARM, length: 0.2844628097518332, volume: 0.2268758526603001,
  height: 0.7975363756613757}
- {id: 3, label: LOWBODY, length: 0.07560029923654954, volume: 0.18485675306957708,
  height: 0.5719576719576721}
- {id: 4, label: LEG_B, length: 0.22595445633575026, volume: 0.238881309686221, height: 0.24489795918367338}
- {id: 5, label: LEG_A, length: 0.23774182842345457, volume: 0.2508867667121419, height: 0.24920634920634913}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]

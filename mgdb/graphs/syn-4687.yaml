id: syn-4687
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 105
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09255500081469101, volume: 0.1772626931567329,
  height: 0.9232876712328768}
- {id: 1, label: ARM_A, length: 0.09882452527218702, volume: 0.08410596026490065,
  height: 0.7328767123287672}
- {id: 2, label: UNLABELED, length: 0.01535713585076475, volume: 0.0050772626931567325,
  height: 0.821917808219178}
- {id: 3, label: ARM_B, length: 0.206721589916846, volume: 0.12891832229580574, height: 0.6937953263497179}
- {id: 4, label: BODY, length: 0.10724864203791158, volume: 0.241280353200883, height: 0.6780821917808217}
- {id: 5, label: LEG_A, length: 0.23417544493090658, volume: 0.1853568800588668, height: 0.2815068493150685}
- {id: 6, label: LEG_B, length: 0.24511766117669306, volume: 0.17799852832965415,
  height: 0.2556039850560398}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]

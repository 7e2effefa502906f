id: syn-4122
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 990
nodes:
- {id: 0, label: ARM_B, length: 0.14063600736809628, volume: 0.10616040294459511,
  height: 0.6396396396396395}
- {id: 1, label: BODY, length: 0.022116361896960413, volume: 0.01833914503422446,
  height: 0.7713963963963963}
- {id: 2, label: LOWBODY, length: 0.13031985075286023, volume: 0.3045331266950794,
  height: 0.6283783783783784}
- {id: 3, label: HEAD, length: 0.09516958547036336, volume: 0.1331525248611649, height: 0.8980855855855856}
- {id: 4, label: LEG_B, length: 0.25710036431998184, volume: 0.17551336691204958,
  height: 0.22812097812097815}
- {id: 5, label: ARM_A, length: 0.12971877600385887, volume: 0.10009040423608419,
  height: 0.6415165165165165}
- {id: 6, label: LEG_A, length: 0.224939054187879, volume: 0.16221102931680226, height: 0.2787644787644787}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]

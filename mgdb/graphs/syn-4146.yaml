id: syn-4146
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_B, length: 0.17308008021175705, volume: 0.104636848584325, height: 0.7310371517027863}
- {id: 1, label: LEG_B, length: 0.2327379183861684, volume: 0.2425112843660238, height: 0.2324561403508771}
- {id: 2, label: BODY, length: 0.08335613901346493, volume: 0.20722199425523183, height: 0.5995065789473684}
- {id: 3, label: HEAD, length: 0.08399376577438188, volume: 0.1248803173300506, height: 0.8149122807017545}
- {id: 4, label: LEG_A, length: 0.21614055563316767, volume: 0.22965394610860349,
  height: 0.2662742382271467}
- {id: 5, label: ARM_A, length: 0.18325981088862026, volume: 0.09000136780194226,
  height: 0.8552631578947367}
- {id: 6, label: UNLABELED, length: 0.027431730092439918, volume: 0.0010942415538230065,
  height: 0.9921052631578947}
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
- [5, 6]

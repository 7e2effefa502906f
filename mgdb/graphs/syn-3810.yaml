id: syn-3810
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1830
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1830
nodes:
- {id: 0, label: ARM_A, length: 0.14765910460435133, volume: 0.09250645994832041,
  height: 0.7088815789473685}
- {id: 1, label: BODY, length: 0.09340837248318869, volume: 0.16744186046511628, height: 0.6897615131578947}
- {id: 2, label: HEAD_UPARM, length: 0.09156659941457335, volume: 0.1549095607235142,
  height: 0.8947368421052632}
- {id: 3, label: LEG_A, length: 0.2684306370101203, volume: 0.24935400516795864, height: 0.26034813596491224}
- {id: 4, label: LOWBODY, length: 0.01975919669122143, volume: 0.014987080103359172,
  height: 0.5544590643274853}
- {id: 5, label: ARM_B, length: 0.06091797892674499, volume: 0.09186046511627906,
  height: 0.6483552631578947}
- {id: 6, label: LEG_B, length: 0.23411651933675334, volume: 0.1799741602067183, height: 0.25295797633618927}
- {id: 7, label: LOWARM_A, length: 0.08414159153304666, volume: 0.048966408268733844,
  height: 0.5381241565452092}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]

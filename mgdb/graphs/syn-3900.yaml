id: syn-3900
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1770
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1770
nodes:
- {id: 0, label: LEG_B, length: 0.13953543259607382, volume: 0.0814419225634179, height: 0.15730337078651682}
- {id: 1, label: LEG_A, length: 0.18366202183589878, volume: 0.09759679572763685,
  height: 0.13412921348314608}
- {id: 2, label: LEG_A, length: 0.028674883802176573, volume: 0.01335113484646195,
  height: 0.014981273408239699}
- {id: 3, label: BODY_LEGS, length: 0.1859117812187974, volume: 0.4762349799732978,
  height: 0.49438202247191}
- {id: 4, label: BODY, length: 0.018543958225708358, volume: 0.025367156208277706,
  height: 0.7022471910112359}
- {id: 5, label: ARM_B, length: 0.20275270649195504, volume: 0.09826435246995995,
  height: 0.8324237560192616}
- {id: 6, label: HEAD, length: 0.0770648923269417, volume: 0.11655540720961283, height: 0.7977528089887641}
- {id: 7, label: ARM_A, length: 0.16385432350244833, volume: 0.09118825100133512,
  height: 0.8124757845796202}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]

id: syn-3966
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3750
nodes:
- {id: 0, label: BODY_LEGS, length: 0.197047470694449, volume: 0.491414340018351,
  height: 0.5003246753246753}
- {id: 1, label: BODY_LEGS, length: 0.34184929200619485, volume: 0.19412767073010878,
  height: 0.1297043010752688}
- {id: 2, label: ARM_B, length: 0.1932341160939854, volume: 0.09857124131603093, height: 0.8407907196969698}
- {id: 3, label: HEAD, length: 0.08097919636765746, volume: 0.11967492462970244, height: 0.8058080808080808}
- {id: 4, label: ARM_A, length: 0.18688992483771338, volume: 0.09621182330580678,
  height: 0.8379498106060607}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [2, 3]
- [2, 4]
- [3, 4]

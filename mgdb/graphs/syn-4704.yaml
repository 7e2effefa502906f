id: syn-4704
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1725
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1725
nodes:
- {id: 0, label: BODY_LEGS, length: 0.13254460558547376, volume: 0.37119359857746165,
  height: 0.5588925967123965}
- {id: 1, label: ARM_B, length: 0.13339134965699506, volume: 0.10320812032303474,
  height: 0.8114143920595533}
- {id: 2, label: LEG_A, length: 0.18694163896307622, volume: 0.14884789212417573,
  height: 0.1946848500743072}
- {id: 3, label: BODY, length: 0.015753865879548554, volume: 0.018004000889086463,
  height: 0.7258064516129034}
- {id: 4, label: HEAD, length: 0.12197516954730721, volume: 0.11780395643476328, height: 0.854241338112306}
- {id: 5, label: ARM_A, length: 0.1650056816779018, volume: 0.08068459657701711, height: 0.7452956989247312}
- {id: 6, label: LEG_B, length: 0.1966616241475098, volume: 0.1533674149811069, height: 0.18032087386926096}
- {id: 7, label: UNLABELED, length: 0.0477260645421876, volume: 0.006890420093354078,
  height: 0.9516129032258064}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 3]
- [1, 4]
- [1, 7]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]

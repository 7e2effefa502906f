id: syn-1425
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.1298715509374371, volume: 0.06581260989701081, height: 0.13240857503152587}
- {id: 1, label: ARM_B, length: 0.20796021884792, volume: 0.10725948254207487, height: 0.5663670015864624}
- {id: 2, label: LEG_A, length: 0.10050241580097001, volume: 0.17658879678472747,
  height: 0.38508518161362904}
- {id: 3, label: HEAD, length: 0.08746678352834084, volume: 0.10725948254207487, height: 0.8678881388621025}
- {id: 4, label: BODY, length: 0.07533162376799052, volume: 0.1985681989449887, height: 0.5905282331511841}
- {id: 5, label: LEG_A, length: 0.2339710860344247, volume: 0.25219794021602615, height: 0.2315899037210512}
- {id: 6, label: ARM_A, length: 0.1648963210829168, volume: 0.09231348907309722, height: 0.622950819672131}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]

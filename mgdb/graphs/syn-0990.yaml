id: syn-0990
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16871806472407203, volume: 0.10660173160173159,
  height: 0.8544624746450303}
- {id: 1, label: LEG_B, length: 0.24424014830242446, volume: 0.23782467532467533,
  height: 0.286764705882353}
- {id: 2, label: BODY, length: 0.07364136083181283, volume: 0.17406204906204906, height: 0.66289592760181}
- {id: 3, label: HEAD, length: 0.09184771927620987, volume: 0.13735569985569984, height: 0.8887867647058825}
- {id: 4, label: LEG_A, length: 0.24889499782097788, volume: 0.2379148629148629, height: 0.2734593837535014}
- {id: 5, label: ARM_A, length: 0.17265770904450303, volume: 0.10624098124098123,
  height: 0.8544624746450303}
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

id: syn-4673
topology: ARM*2+BODY+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.20293543329086114, volume: 0.10894024119113387,
  height: 0.767008547008547}
- {id: 1, label: BODY_LEGS, length: 0.3412926660727282, volume: 0.5824967998383076,
  height: 0.3273202614379085}
- {id: 2, label: BODY, length: 0.05041922641467521, volume: 0.055244896584248464,
  height: 0.7081481481481483}
- {id: 3, label: LOWBODY, length: 0.09145499467209868, volume: 0.03617867008017247,
  height: 0.6451282051282053}
- {id: 4, label: HEAD, length: 0.10393587518154317, volume: 0.1272653776190797, height: 0.8925490196078432}
- {id: 5, label: ARM_A, length: 0.1444772388618051, volume: 0.08138516472411239, height: 0.7333333333333334}
- {id: 6, label: UNLABELED, length: 0.028074341774154136, volume: 0.0009432055514383885,
  height: 0.7277777777777777}
- {id: 7, label: UNLABELED, length: 0.037410223732134415, volume: 0.007545644411507108,
  height: 0.6422222222222221}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 7]
- [4, 5]
- [5, 7]

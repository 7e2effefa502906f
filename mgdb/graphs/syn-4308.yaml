id: syn-4308
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 270
nodes:
- {id: 0, label: UNLABELED, length: 0.02529021300356569, volume: 0.0007637474541751527,
  height: 0.5150462962962964}
- {id: 1, label: ARM_A, length: 0.1472477446594153, volume: 0.09292260692464357, height: 0.6785426731078905}
- {id: 2, label: BODY, length: 0.026141472672972926, volume: 0.023039714867617106,
  height: 0.7805555555555556}
- {id: 3, label: HEAD, length: 0.08824486571509987, volume: 0.1311099796334012, height: 0.9027777777777778}
- {id: 4, label: LEG_A, length: 0.2544878546836525, volume: 0.24478105906313644, height: 0.2856691919191919}
- {id: 5, label: LOWBODY, length: 0.08317828802532516, volume: 0.16395112016293278,
  height: 0.6736111111111112}
- {id: 6, label: ARM_B, length: 0.12262103986133381, volume: 0.10450610997963339,
  height: 0.709795321637427}
- {id: 7, label: LEG_B, length: 0.25278852137863467, volume: 0.23892566191446027,
  height: 0.27932098765432095}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]

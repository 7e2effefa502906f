id: syn-4202
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 720
nodes:
- {id: 0, label: UNLABELED, length: 0.027574083400184884, volume: 0.001204335608189482,
  height: 0.9927710843373492}
- {id: 1, label: ARM_A, length: 0.1903588364689409, volume: 0.11334136223738792, height: 0.8429580390527628}
- {id: 2, label: LOWBODY, length: 0.12458562531272643, volume: 0.326241134751773,
  height: 0.5779640300331761}
- {id: 3, label: LEG_A, length: 0.18910896677965142, volume: 0.17516392345778134,
  height: 0.25200803212851397}
- {id: 4, label: LEG_B, length: 0.19509939182447159, volume: 0.17181854676836608,
  height: 0.21697601215673495}
- {id: 5, label: HEAD, length: 0.08122176770958543, volume: 0.11360899237254113, height: 0.8373493975903614}
- {id: 6, label: BODY, length: 0.01635397857929047, volume: 0.021544225879834067,
  height: 0.7289156626506024}
- {id: 7, label: ARM_B, length: 0.17569734992514893, volume: 0.07707747892412685,
  height: 0.780411970462495}
edges:
- [0, 1]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [5, 6]
- [5, 7]
- [6, 7]

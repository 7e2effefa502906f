id: syn-4645
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1725
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1725
nodes:
- {id: 0, label: ARM_B, length: 0.1568862390983111, volume: 0.09350703929396934, height: 0.7516666666666667}
- {id: 1, label: LEG_B, length: 0.17229209323581954, volume: 0.1122084471527632, height: 0.133578431372549}
- {id: 2, label: LEG_A, length: 0.052669721629296555, volume: 0.04601807102332423,
  height: 0.17583333333333337}
- {id: 3, label: BODY, length: 0.0173802767066993, volume: 0.015129228829586049, height: 0.6083333333333334}
- {id: 4, label: HEAD, length: 0.07797428145716108, volume: 0.1077957554108006, height: 0.7666666666666667}
- {id: 5, label: LEG_A, length: 0.04872065557996601, volume: 0.07032289696714997,
  height: 0.2694444444444444}
- {id: 6, label: BODY_LEGS, length: 0.1296256094690732, volume: 0.3733277299152483,
  height: 0.36694444444444446}
- {id: 7, label: ARM_A, length: 0.1787314558959797, volume: 0.09841003011837221, height: 0.7942857142857142}
- {id: 8, label: LEG_B, length: 0.02937089395199783, volume: 0.015759613364152134,
  height: 0.30833333333333335}
- {id: 9, label: LEG_A, length: 0.13634877297569567, volume: 0.06752118792463403,
  height: 0.1339506172839506}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [5, 8]
- [5, 9]
- [6, 7]
- [8, 9]

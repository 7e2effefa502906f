id: syn-3413
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03754799641748023, volume: 0.0016834004689472734,
  height: 0.8385598141695703}
- {id: 1, label: ARM_B, length: 0.14126428799303456, volume: 0.09150483977634824,
  height: 0.8499382984901277}
- {id: 2, label: LEG_B, length: 0.19247565992151236, volume: 0.24367221788011786,
  height: 0.40272263187748153}
- {id: 3, label: BODY, length: 0.0739147773933472, volume: 0.03565201707449047, height: 0.7725105446543188}
- {id: 4, label: LOWBODY, length: 0.060103046578192175, volume: 0.150664341970781,
  height: 0.6658318815331012}
- {id: 5, label: HEAD, length: 0.12609839124503558, volume: 0.1406240606024169, height: 0.9232360627177699}
- {id: 6, label: LEG_A, length: 0.20332543199257383, volume: 0.24373233932543736,
  height: 0.2697274031563845}
- {id: 7, label: ARM_A, length: 0.1652704084588241, volume: 0.09246678290146096, height: 0.8482437140973726}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]

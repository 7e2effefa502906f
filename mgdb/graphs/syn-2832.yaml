id: syn-2832
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1654551529699748, volume: 0.08345213290931024, height: 0.7472190257000384}
- {id: 1, label: LEG_B, length: 0.22571277752922628, volume: 0.23006908652264502,
  height: 0.29122901517191846}
- {id: 2, label: LOWBODY, length: 0.07191915857879039, volume: 0.18938480096501809,
  height: 0.6829817158931083}
- {id: 3, label: BODY, length: 0.019825983366986346, volume: 0.02555104726395438,
  height: 0.7974683544303797}
- {id: 4, label: HEAD, length: 0.06704130778659897, volume: 0.11075775852615419, height: 0.9113924050632911}
- {id: 5, label: ARM_A, length: 0.18537684497604226, volume: 0.10023028840881675,
  height: 0.8526452450503083}
- {id: 6, label: LEG_A, length: 0.24087245198892518, volume: 0.2590196293453229, height: 0.28756897111327484}
- {id: 7, label: UNLABELED, length: 0.023796322803455876, volume: 0.0015352560587783746,
  height: 0.8556962025316455}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [5, 7]

id: syn-3622
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17644807457549996, volume: 0.10079740842262645,
  height: 0.8318979266347688}
- {id: 1, label: BODY, length: 0.016637749551997368, volume: 0.011774233740343882,
  height: 0.6578947368421053}
- {id: 2, label: HEAD, length: 0.07669130239985804, volume: 0.1287690007475704, height: 0.7526315789473684}
- {id: 3, label: LOWBODY, length: 0.06155044115496134, volume: 0.12465736356840268,
  height: 0.5839181286549708}
- {id: 4, label: ARM_A, length: 0.15684315733746473, volume: 0.10347620234238725,
  height: 0.7148325358851674}
- {id: 5, label: BODY_LEGS, length: 0.27232809765866084, volume: 0.3323573386493895,
  height: 0.2565162907268171}
- {id: 6, label: LEG_A, length: 0.18785098616788454, volume: 0.19436830301520058,
  height: 0.39104339796860565}
- {id: 7, label: UNLABELED, length: 0.019130582140870114, volume: 0.00074757039621231,
  height: 0.7184210526315788}
- {id: 8, label: UNLABELED, length: 0.03251960901280309, volume: 0.003052579117866932,
  height: 0.7157894736842105}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [7, 8]

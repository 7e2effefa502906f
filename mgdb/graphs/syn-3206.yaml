id: syn-3206
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.14008056137388117, volume: 0.08104996546166243,
  height: 0.7016666666666667}
- {id: 1, label: BODY, length: 0.02041495794146631, volume: 0.02885869982347072, height: 0.7638888888888888}
- {id: 2, label: HEAD, length: 0.07453989639771401, volume: 0.11313224345690383, height: 0.8958333333333334}
- {id: 3, label: LEG_B, length: 0.24834367713686384, volume: 0.24721774503031696,
  height: 0.26666666666666666}
- {id: 4, label: LOWBODY, length: 0.07150824815805096, volume: 0.17737355130861923,
  height: 0.6388888888888888}
- {id: 5, label: ARM_A, length: 0.18755940783242525, volume: 0.10814337247678256,
  height: 0.8284534534534533}
- {id: 6, label: LEG_A, length: 0.22649962738938262, volume: 0.2435336556911505, height: 0.2830969267139481}
- {id: 7, label: UNLABELED, length: 0.014907979279542799, volume: 0.00030700744493053955,
  height: 0.8298611111111112}
- {id: 8, label: UNLABELED, length: 0.01614564449067303, volume: 0.00038375930616317447,
  height: 0.8194444444444444}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]

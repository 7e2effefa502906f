id: syn-0985
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.15570554765547379, volume: 0.10052910052910054,
  height: 0.7740147783251231}
- {id: 1, label: LEG_B, length: 0.21887929467770728, volume: 0.2612433862433862, height: 0.25587406015037595}
- {id: 2, label: LOWBODY, length: 0.05777355001673229, volume: 0.07696759259259259,
  height: 0.5766369047619049}
- {id: 3, label: BODY, length: 0.04938184244897708, volume: 0.07572751322751323, height: 0.6079545454545455}
- {id: 4, label: HEAD, length: 0.14449061547014302, volume: 0.1380621693121693, height: 0.9043367346938774}
- {id: 5, label: LEG_A, length: 0.21806360207549264, volume: 0.24859457671957672,
  height: 0.25587406015037595}
- {id: 6, label: ARM_A, length: 0.15570554765547379, volume: 0.09887566137566138,
  height: 0.7740147783251231}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]

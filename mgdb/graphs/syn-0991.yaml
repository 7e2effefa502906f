id: syn-0991
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18484736547585243, volume: 0.10671037057270326,
  height: 0.8484701311316174}
- {id: 1, label: BODY, length: 0.05326442153520041, volume: 0.10343257761995811, height: 0.6917057902973397}
- {id: 2, label: HEAD, length: 0.09694178436762128, volume: 0.14267504324865699, height: 0.8864954432477217}
- {id: 3, label: ARM_A, length: 0.18484736547585243, volume: 0.10971501411271964,
  height: 0.8484701311316174}
- {id: 4, label: BODY_LEGS, length: 0.2809377202578108, volume: 0.3434398616042975,
  height: 0.31072147168726655}
- {id: 5, label: LEG_A, length: 0.19916134288766255, volume: 0.19402713284166437,
  height: 0.45857497928748964}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]

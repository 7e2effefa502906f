id: syn-1840
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.192431895468923, volume: 0.09879401833092136, height: 0.8784271284271284}
- {id: 1, label: LEG_B, length: 0.22575175475475864, volume: 0.2399421128798842, height: 0.4005359719645433}
- {id: 2, label: BODY, length: 0.07314211993459645, volume: 0.19160636758321273, height: 0.6756132756132757}
- {id: 3, label: HEAD, length: 0.07769499638989513, volume: 0.12175590931017849, height: 0.8953399541634834}
- {id: 4, label: LEG_A, length: 0.24150579255784238, volume: 0.25142305836951273,
  height: 0.25748917748917755}
- {id: 5, label: ARM_A, length: 0.18947344089398452, volume: 0.09647853352629039,
  height: 0.8787878787878788}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

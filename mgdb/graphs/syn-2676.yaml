id: syn-2676
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17919465595748724, volume: 0.10903722450701255,
  height: 0.6644870677128741}
- {id: 1, label: LEG_B, length: 0.2545194134134721, volume: 0.24928819993672885, height: 0.2714203565267395}
- {id: 2, label: LEG_A, length: 0.2347986028439438, volume: 0.25920067489191184, height: 0.2891328828828829}
- {id: 3, label: BODY, length: 0.07523396662440256, volume: 0.1800063271116735, height: 0.6556869369369368}
- {id: 4, label: UNLABELED, length: 0.01510371833119084, volume: 0.009807023093957607,
  height: 0.7807807807807807}
- {id: 5, label: HEAD, length: 0.07168708557872586, volume: 0.10903722450701255, height: 0.8986486486486486}
- {id: 6, label: ARM_A, length: 0.16946255725077758, volume: 0.08362332595170303,
  height: 0.654054054054054}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]

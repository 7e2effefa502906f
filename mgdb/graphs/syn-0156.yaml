id: syn-0156
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18818405958410175, volume: 0.1010766511328941, height: 0.8645833333333334}
- {id: 1, label: BODY, length: 0.06669806036655118, volume: 0.1748352884460871, height: 0.6967670011148274}
- {id: 2, label: HEAD, length: 0.0961093983699145, volume: 0.11698537682789652, height: 0.9267734553775743}
- {id: 3, label: LEG_B, length: 0.2516861048215792, volume: 0.29937329262413626, height: 0.29710144927536236}
- {id: 4, label: ARM_A, length: 0.1850309771327981, volume: 0.09721999035834805, height: 0.8641304347826086}
- {id: 5, label: LEG_A, length: 0.2122913997250552, volume: 0.21050940061063794, height: 0.4677536231884058}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]

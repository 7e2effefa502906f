id: syn-1970
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_r+knee_raised_r+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17687723609522732, volume: 0.10275372190327917,
  height: 0.8606811145510836}
- {id: 1, label: LEG_B, length: 0.21736053203488884, volume: 0.2393694657974117, height: 0.4596291866028708}
- {id: 2, label: BODY, length: 0.0759713076070977, volume: 0.17534299892964872, height: 0.6916118421052632}
- {id: 3, label: HEAD, length: 0.1438114207373574, volume: 0.12669066848302035, height: 0.9314882032667875}
- {id: 4, label: LEG_A, length: 0.24889958496374429, volume: 0.2556193441665856, height: 0.26728586171310625}
- {id: 5, label: ARM_A, length: 0.1370799185616844, volume: 0.10022380072005449, height: 0.8374060150375938}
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

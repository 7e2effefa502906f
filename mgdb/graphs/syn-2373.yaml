id: syn-2373
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+rest
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1715598398752729, volume: 0.1063655945925871, height: 0.7377819548872181}
- {id: 1, label: LEG_B, length: 0.24265790513460103, volume: 0.23219193344722572,
  height: 0.2673572228443448}
- {id: 2, label: BODY, length: 0.07263569705732666, volume: 0.19059644952833693, height: 0.665296052631579}
- {id: 3, label: HEAD, length: 0.08207444044841491, volume: 0.1246378964569561, height: 0.8939628482972135}
- {id: 4, label: LEG_A, length: 0.24049157637088972, volume: 0.23709425833766617,
  height: 0.28289473684210525}
- {id: 5, label: ARM_A, length: 0.14685610076458716, volume: 0.10547426279432519,
  height: 0.7064777327935221}
- {id: 6, label: UNLABELED, length: 0.019193971281746065, volume: 0.0007427764985515859,
  height: 0.5328947368421052}
- {id: 7, label: UNLABELED, length: 0.024530469067161623, volume: 0.0028968283443511844,
  height: 0.5197368421052632}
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
- [5, 6]
- [5, 7]
- [6, 7]

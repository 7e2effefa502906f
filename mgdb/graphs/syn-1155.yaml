id: syn-1155
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18433072510872572, volume: 0.11876923076923077,
  height: 0.7766047297297297}
- {id: 1, label: BODY, length: 0.060324387099673284, volume: 0.11507692307692309,
  height: 0.6565315315315317}
- {id: 2, label: HEAD, length: 0.09555232517351747, volume: 0.15446153846153848, height: 0.8776671408250354}
- {id: 3, label: LEG_A, length: 0.2482489963854357, volume: 0.28606593406593406, height: 0.29054054054054057}
- {id: 4, label: ARM_A, length: 0.11823184746283921, volume: 0.11076923076923077,
  height: 0.7002133712660029}
- {id: 5, label: LEG_A, length: 0.06664445739377595, volume: 0.11534065934065935,
  height: 0.5582120582120581}
- {id: 6, label: LEG_B, length: 0.02752758782996364, volume: 0.02189010989010989,
  height: 0.5261261261261262}
- {id: 7, label: LEG_A, length: 0.10029757291075876, volume: 0.05002197802197802,
  height: 0.3626126126126125}
- {id: 8, label: LOWARM_A, length: 0.034105951632206394, volume: 0.01432967032967033,
  height: 0.5801158301158301}
- {id: 9, label: LEG_B, length: 0.047156323900693506, volume: 0.010637362637362638,
  height: 0.5408622908622908}
- {id: 10, label: UNLABELED, length: 0.017579825102410532, volume: 0.0026373626373626374,
  height: 0.5624999999999999}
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
- [4, 8]
- [4, 9]
- [4, 10]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 9]
- [8, 9]
- [8, 10]
- [9, 10]

id: syn-2862
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1560613833240001, volume: 0.10573343261355177, height: 0.6007259528130672}
- {id: 1, label: HEAD, length: 0.08038395147010659, volume: 0.10956281246675888, height: 0.7787134502923978}
- {id: 2, label: LOWBODY, length: 0.08849237930579744, volume: 0.19583023082650786,
  height: 0.5890608875128999}
- {id: 3, label: BODY, length: 0.013688754446163338, volume: 0.010105307945963198,
  height: 0.6865497076023391}
- {id: 4, label: LEG_B, length: 0.2358815862955099, volume: 0.2466758855440911, height: 0.35390749601275917}
- {id: 5, label: ARM_A, length: 0.16695522867221976, volume: 0.08392724178278908,
  height: 0.8525105868118573}
- {id: 6, label: LEG_A, length: 0.2585367164862029, volume: 0.24816508882033833, height: 0.22840755735492577}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]

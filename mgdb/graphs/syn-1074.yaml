id: syn-1074
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l+a_pose+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
  left_arm_pose: a_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1473692470375306, volume: 0.10782639949681011, height: 0.8341995841995843}
- {id: 1, label: BODY, length: 0.06767352265679577, volume: 0.14026417467876717, height: 0.668918918918919}
- {id: 2, label: UNLABELED, length: 0.01421857626910472, volume: 0.006020307305238565,
  height: 0.7702702702702702}
- {id: 3, label: LEG_B, length: 0.2527283979008142, volume: 0.2795399406954802, height: 0.29054054054054046}
- {id: 4, label: HEAD, length: 0.08684683522662447, volume: 0.13361488004313055, height: 0.891891891891892}
- {id: 5, label: LEG_A, length: 0.20721529761516458, volume: 0.22275137029382688,
  height: 0.4512802275960172}
- {id: 6, label: ARM_A, length: 0.151644327803647, volume: 0.10584958217270193, height: 0.7545945945945947}
- {id: 7, label: UNLABELED, length: 0.01917331256982863, volume: 0.0009884086620540928,
  height: 0.6013513513513513}
- {id: 8, label: UNLABELED, length: 0.012346665191140197, volume: 0.001617395992452152,
  height: 0.608108108108108}
- {id: 9, label: UNLABELED, length: 0.020609680459047628, volume: 0.000628987330398059,
  height: 0.5743243243243243}
- {id: 10, label: UNLABELED, length: 0.02017413727030207, volume: 0.0008985533291400844,
  height: 0.5743243243243243}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
- [8, 10]
- [9, 10]

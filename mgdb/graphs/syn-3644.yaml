id: syn-3644
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l+kick_r+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
  left_arm_pose: kick_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.04796527935093713, volume: 0.03900156006240249,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.16231944506420026, volume: 0.13182527301092042,
  height: 0.6899047619047619}
- {id: 2, label: BODY, length: 0.018644553452629362, volume: 0.012600504020160806,
  height: 0.7522222222222221}
- {id: 3, label: LEG_B, length: 0.2123264015960145, volume: 0.20706828273130923, height: 0.2506060606060606}
- {id: 4, label: UNLABELED, length: 0.008523955684729656, volume: 0.004560182407296292,
  height: 0.5111111111111111}
- {id: 5, label: LOWBODY, length: 0.06611043152560564, volume: 0.12936517460698427,
  height: 0.6205555555555555}
- {id: 6, label: LOWBODY, length: 0.011650841148443905, volume: 0.015360614424576983,
  height: 0.7451851851851852}
- {id: 7, label: HEAD, length: 0.0807627603885161, volume: 0.12306492259690387, height: 0.8799999999999999}
- {id: 8, label: LEG_A, length: 0.20992043736080063, volume: 0.2394695787831513, height: 0.2763888888888889}
- {id: 9, label: ARM_A, length: 0.18177589442812284, volume: 0.09768390735629424,
  height: 0.7719999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]

id: syn-0291
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10452376441450689, volume: 0.10388864973453868,
  height: 0.6343309253525972}
- {id: 1, label: LEG_A, length: 0.26140507378455274, volume: 0.2595781317262161, height: 0.24921277552856494}
- {id: 2, label: LOWBODY, length: 0.06339998878640571, volume: 0.14320562491031713,
  height: 0.5798470535312641}
- {id: 3, label: BODY, length: 0.01647359632833433, volume: 0.022958817620892524,
  height: 0.7173489278752436}
- {id: 4, label: LEG_A, length: 0.10467452681697097, volume: 0.1724781173769551, height: 0.39571150097465896}
- {id: 5, label: HEAD_UPARM, length: 0.09460012496703277, volume: 0.14794088104462622,
  height: 0.868421052631579}
- {id: 6, label: ARM_A, length: 0.21418119392524457, volume: 0.08509111780743292,
  height: 0.5844054580896686}
- {id: 7, label: LEG_B, length: 0.14074173097695197, volume: 0.06485865977902139,
  height: 0.14518179506737858}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]

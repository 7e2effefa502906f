id: syn-0261
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19269837714992133, volume: 0.14445847805494155,
  height: 0.5844651952461801}
- {id: 1, label: LEG_B, length: 0.22257260551401492, volume: 0.19861067256078305,
  height: 0.2006578947368421}
- {id: 2, label: UNLABELED, length: 0.016177234633667194, volume: 0.009788443321755604,
  height: 0.42251461988304095}
- {id: 3, label: BODY, length: 0.07596797717332837, volume: 0.19087464477423427, height: 0.5397660818713449}
- {id: 4, label: HEAD, length: 0.0786763663190096, volume: 0.11098831701926111, height: 0.7557565789473684}
- {id: 5, label: LEG_A, length: 0.23766792755302804, volume: 0.24707925481528256,
  height: 0.22034252297410184}
- {id: 6, label: ARM_A, length: 0.1762395116570306, volume: 0.0982001894537417, height: 0.812280701754386}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]

id: syn-3148
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l+arms_forward+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
  left_arm_pose: arms_forward
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16858059633420835, volume: 0.10147461234417757,
  height: 0.7434413580246912}
- {id: 1, label: LEG_B, length: 0.2338264851688706, volume: 0.23358163575554883, height: 0.27195517030032396}
- {id: 2, label: BODY, length: 0.08081156694584099, volume: 0.19512009729401034, height: 0.672382258802012}
- {id: 3, label: UNLABELED, length: 0.012029703433691067, volume: 0.0038765582243843115,
  height: 0.7901234567901235}
- {id: 4, label: HEAD, length: 0.07627622247514577, volume: 0.1182730313165096, height: 0.9012345679012346}
- {id: 5, label: LEG_A, length: 0.24328886451783965, volume: 0.2447552447552448, height: 0.26724279835390946}
- {id: 6, label: ARM_A, length: 0.1851865611244036, volume: 0.10291882031012466, height: 0.844054580896686}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]

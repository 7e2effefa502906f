id: syn-1520
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l+a_pose+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
  left_arm_pose: a_pose
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.17695620803773637, volume: 0.09928600296376128,
  height: 0.7684294871794871}
- {id: 1, label: LEG_B, length: 0.25378370908954456, volume: 0.2614845749696888, height: 0.26018099547511314}
- {id: 2, label: BODY, length: 0.07668897987045523, volume: 0.1922403340967264, height: 0.6802413273001509}
- {id: 3, label: LEG_A, length: 0.20949706131938206, volume: 0.24087296241411826,
  height: 0.4687304565353346}
- {id: 4, label: HEAD, length: 0.08047025551912448, volume: 0.10750370470160311, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.1752632812105035, volume: 0.09780412232251111, height: 0.733863837312113}
- {id: 6, label: UNLABELED, length: 0.027340504953253904, volume: 0.0008082985315910009,
  height: 0.5666666666666665}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]

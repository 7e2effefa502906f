id: syn-3640
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l+kick_r+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
  left_arm_pose: kick_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.15445681410106457, volume: 0.11456657730116175,
  height: 0.6706666666666665}
- {id: 1, label: LEG_B, length: 0.24035202141492978, volume: 0.24527852249031876,
  height: 0.2565925925925926}
- {id: 2, label: BODY, length: 0.07095373123812548, volume: 0.1650878760798332, height: 0.6208333333333332}
- {id: 3, label: HEAD, length: 0.09295240328926821, volume: 0.12689901697944594, height: 0.8726666666666665}
- {id: 4, label: LEG_A, length: 0.23061668083872608, volume: 0.23681858802502234,
  height: 0.2763888888888889}
- {id: 5, label: ARM_A, length: 0.21066834911788573, volume: 0.11134941912421806,
  height: 0.7710569105691056}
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

id: syn-0710
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2840194697487163, volume: 0.23983695053431747,
  height: 0.8913043478260869}
- {id: 1, label: LEG_B, length: 0.2309852876197779, volume: 0.2381844221659138, height: 0.39684210526315794}
- {id: 2, label: BODY, length: 0.0818765678745295, volume: 0.1812272777349344, height: 0.6542222222222223}
- {id: 3, label: LEG_A, length: 0.2643343323846131, volume: 0.23917593918695598, height: 0.25617021276595736}
- {id: 4, label: ARM_A, length: 0.13878434237236326, volume: 0.10157541037787814,
  height: 0.7012121212121213}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

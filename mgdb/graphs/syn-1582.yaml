id: syn-1582
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.26920157347180923, volume: 0.21383231949219783,
  height: 0.8910291689598238}
- {id: 1, label: LEG_B, length: 0.23848255007097782, volume: 0.2472890769637662, height: 0.39333127508490273}
- {id: 2, label: BODY, length: 0.08781672016663299, volume: 0.20060830468130125, height: 0.6652601969057667}
- {id: 3, label: LEG_A, length: 0.26255596196872166, volume: 0.24252843163184343,
  height: 0.250632911392405}
- {id: 4, label: ARM_A, length: 0.14194319432185834, volume: 0.0957418672308913, height: 0.7041139240506329}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

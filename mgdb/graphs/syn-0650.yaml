id: syn-0650
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.28243751799987704, volume: 0.2316855934090403,
  height: 0.8913043478260869}
- {id: 1, label: LEG_B, length: 0.2287716769510827, volume: 0.23446893787575146, height: 0.3929129129129129}
- {id: 2, label: BODY, length: 0.07188921285387326, volume: 0.1721220218214206, height: 0.6603174603174602}
- {id: 3, label: LEG_A, length: 0.2582631894508296, volume: 0.256958361166778, height: 0.25626477541371145}
- {id: 4, label: ARM_A, length: 0.15863840274433755, volume: 0.10476508572700956,
  height: 0.7413333333333333}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

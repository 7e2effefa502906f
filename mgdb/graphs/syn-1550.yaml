id: syn-1550
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_r+arms_forward+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_r
  left_arm_pose: arms_forward
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.250540792346796, volume: 0.2533476164970541, height: 0.4687304565353346}
- {id: 1, label: BODY_ARM, length: 0.09490971617693139, volume: 0.21732726298875202,
  height: 0.6730769230769231}
- {id: 2, label: HEAD_UPARM, length: 0.11775712137051697, volume: 0.18197643277986075,
  height: 0.8846153846153845}
- {id: 3, label: LEG_A, length: 0.3075586518950085, volume: 0.258168184252812, height: 0.26018099547511314}
- {id: 4, label: ARM_A, length: 0.2292337182107471, volume: 0.08918050348152116, height: 0.8294159544159545}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

id: syn-2485
topology: BODY+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.3004044260053838, volume: 0.25255999374658017, height: 0.46773504273504274}
- {id: 1, label: BODY, length: 0.07954710371897854, volume: 0.10005471742359104, height: 0.6402486402486403}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.1759469755087994, volume: 0.3272883608223247,
  height: 0.8525641025641025}
- {id: 3, label: LEG_A, length: 0.3359419471871401, volume: 0.25349800672242634, height: 0.2701400254591743}
- {id: 4, label: LOWARM_A, length: 0.10815954757969812, volume: 0.06659892128507777,
  height: 0.7124542124542125}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

id: syn-3128
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2774083055863191, volume: 0.22619586539912478,
  height: 0.8920579201404125}
- {id: 1, label: LEG_B, length: 0.20976885774987716, volume: 0.23917307982495847,
  height: 0.40348837209302324}
- {id: 2, label: BODY, length: 0.0767724464851407, volume: 0.1807756149087068, height: 0.6576227390180879}
- {id: 3, label: LEG_A, length: 0.2533914038199478, volume: 0.2471706654594839, height: 0.25844668714348396}
- {id: 4, label: ARM_A, length: 0.18265898635871497, volume: 0.10668477440772596,
  height: 0.7198731501057082}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

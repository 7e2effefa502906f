id: syn-2818
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2812003184442538, volume: 0.25623224992111077, height: 0.45883065213630836}
- {id: 1, label: HEAD_UPARM, length: 0.09967604815967153, volume: 0.17197854212685387,
  height: 0.8963414634146342}
- {id: 2, label: BODY_ARM, length: 0.10140900694496068, volume: 0.22330914063321763,
  height: 0.6946437111429938}
- {id: 3, label: ARM_A, length: 0.20229472274531268, volume: 0.10003155569580309,
  height: 0.7146341463414634}
- {id: 4, label: LEG_A, length: 0.3154199037058013, volume: 0.24844851162301462, height: 0.2706703482129161}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

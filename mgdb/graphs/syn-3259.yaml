id: syn-3259
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r+upper_arm_on_body_l+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.30263843521607525, volume: 0.24944235058841624,
  height: 0.46839532041208315}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.13164895911267582, volume: 0.2592877470963772,
  height: 0.8795180722891567}
- {id: 2, label: BODY_ARM, length: 0.09782594477839911, volume: 0.14537343281286053,
  height: 0.6741633199464525}
- {id: 3, label: ARM_A, length: 0.12928335457877713, volume: 0.0882239827705561, height: 0.7228915662650601}
- {id: 4, label: LEG_A, length: 0.33860330631407276, volume: 0.25767248673178983,
  height: 0.26786390846404484}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

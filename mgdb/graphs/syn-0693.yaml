id: syn-0693
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.27657548715754116, volume: 0.21353300055463115,
  height: 0.4471280942081231}
- {id: 1, label: BODY_ARM, length: 0.10334328253386535, volume: 0.2448141985579589,
  height: 0.6914954337899543}
- {id: 2, label: LEG_A, length: 0.3415021324227325, volume: 0.2881863560732113, height: 0.27602273786226816}
- {id: 3, label: HEAD_UPARM, length: 0.0981371973199297, volume: 0.153300055463117,
  height: 0.9035007610350076}
- {id: 4, label: ARM_A, length: 0.1804419005659312, volume: 0.10016638935108152, height: 0.7163470319634704}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

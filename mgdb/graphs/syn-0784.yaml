id: syn-0784
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.26126130822547894, volume: 0.09576812871941813,
  height: 0.8244863013698629}
- {id: 1, label: BODY_LEGS, length: 0.46024822257770637, volume: 0.6361031518624642,
  height: 0.36372224846480866}
- {id: 2, label: BODY, length: 0.021591537403081097, volume: 0.010910293145250168,
  height: 0.7671232876712328}
- {id: 3, label: HEAD_UPARM, length: 0.13254215489073018, volume: 0.16971567114833594,
  height: 0.8904109589041096}
- {id: 4, label: ARM_A, length: 0.12435677690300359, volume: 0.08750275512453164,
  height: 0.7183219178082192}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

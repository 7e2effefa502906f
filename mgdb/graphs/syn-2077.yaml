id: syn-2077
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+t_pose+head_on_shoulder_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: t_pose
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.19602132634319996, volume: 0.12268970000928762,
  height: 0.8746246246246246}
- {id: 1, label: LEG_B, length: 0.25171841849192805, volume: 0.24426488344014116,
  height: 0.27871621621621623}
- {id: 2, label: BODY, length: 0.06947664281010099, volume: 0.1751648555772267, height: 0.6959459459459459}
- {id: 3, label: HEAD_UPARM, length: 0.23147743612645402, volume: 0.2229033156868208,
  height: 0.9502457002457002}
- {id: 4, label: LEG_A, length: 0.25130617622831686, volume: 0.23497724528652364,
  height: 0.27871621621621623}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

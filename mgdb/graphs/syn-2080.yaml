id: syn-2080
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+t_pose+head_on_shoulder_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: t_pose
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.16777309559181153, volume: 0.11044664548682488,
  height: 0.8555652426620165}
- {id: 1, label: LEG_B, length: 0.2604173137190203, volume: 0.24574845823210614, height: 0.27871621621621623}
- {id: 2, label: BODY, length: 0.0773647225115738, volume: 0.18585311156793125, height: 0.696509009009009}
- {id: 3, label: HEAD_UPARM, length: 0.23445404300690606, volume: 0.22079985049523457,
  height: 0.953697883930442}
- {id: 4, label: LEG_A, length: 0.25999082517068833, volume: 0.2371519342179032, height: 0.27871621621621623}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

id: syn-0708
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: BODY_ARM, length: 0.10417736148912578, volume: 0.20141303128854995,
  height: 0.6843226788432267}
- {id: 1, label: HEAD_UPARM, length: 0.11212098812035486, volume: 0.19031064259280028,
  height: 0.8904109589041096}
- {id: 2, label: LEG_B, length: 0.28742557693510956, volume: 0.24548615005046542,
  height: 0.4558414077291458}
- {id: 3, label: ARM_A, length: 0.17118425309533253, volume: 0.10485589323763599,
  height: 0.7230494341870162}
- {id: 4, label: LEG_A, length: 0.32509182036007733, volume: 0.2579342828305484, height: 0.263285728164772}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]

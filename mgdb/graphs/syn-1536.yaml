id: syn-1536
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16824872687185002, volume: 0.09908331086546239,
  height: 0.6332752613240418}
- {id: 1, label: LEG_B, length: 0.24737652706654487, volume: 0.23200323537341602,
  height: 0.21438250096786682}
- {id: 2, label: BODY, length: 0.08315714332710676, volume: 0.2170396333243462, height: 0.5490196078431373}
- {id: 3, label: HEAD, length: 0.08581712966972141, volume: 0.11552979239687247, height: 0.7675753228120517}
- {id: 4, label: LEG_A, length: 0.24229472458429388, volume: 0.24440550013480725,
  height: 0.24732076866223215}
- {id: 5, label: ARM_A, length: 0.1731057484804829, volume: 0.09193852790509571, height: 0.8190401258851298}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

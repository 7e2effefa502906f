id: syn-0393
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2519685854144792, volume: 0.22960634635533603, height: 0.4136422136422137}
- {id: 1, label: ARM_A, length: 0.15785950314053276, volume: 0.10956443646160755,
  height: 0.7488612836438924}
- {id: 2, label: BODY, length: 0.09231011278617952, volume: 0.20011974255350995, height: 0.7214285714285715}
- {id: 3, label: LEG_A, length: 0.28349503602327264, volume: 0.25280646609788954,
  height: 0.28053830227743254}
- {id: 4, label: HEAD_UPARM, length: 0.21436676263553595, volume: 0.20790300853165694,
  height: 0.9602721088435374}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

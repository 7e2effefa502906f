id: syn-2085
topology: BODY+BODY_LEGS+HEAD_UPARM+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together+head_on_shoulder_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_A, length: 0.2826358460976117, volume: 0.19778813636779088, height: 0.7533783783783784}
- {id: 1, label: BODY, length: 0.11905951834137611, volume: 0.21926697742436704, height: 0.6891891891891893}
- {id: 2, label: HEAD_UPARM, length: 0.31368996480174666, volume: 0.21625079974408187,
  height: 0.9585166561910748}
- {id: 3, label: BODY_LEGS, length: 0.28461467075926544, volume: 0.36669408646376017,
  height: 0.2714714714714714}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]

id: syn-0831
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.16670678585892232, volume: 0.11316447439939124,
  height: 0.7022332506203472}
- {id: 1, label: BODY, length: 0.08764766072517244, volume: 0.19958691162082834, height: 0.653225806451613}
- {id: 2, label: HEAD_UPARM, length: 0.24181666817746425, volume: 0.21763235134253722,
  height: 0.9419354838709677}
- {id: 3, label: LEG_B, length: 0.2508902035314804, volume: 0.24904880965322318, height: 0.265704584040747}
- {id: 4, label: LEG_A, length: 0.2529386817069605, volume: 0.22056745298402, height: 0.2655389457120377}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

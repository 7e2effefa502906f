id: syn-2929
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2504185188400155, volume: 0.24738565543466778, height: 0.30388357874795485}
- {id: 1, label: ARM_A, length: 0.20791143900906128, volume: 0.10298933136157178,
  height: 0.9341123012009085}
- {id: 2, label: BODY, length: 0.0709089381909085, volume: 0.1698531741840076, height: 0.7146624472573839}
- {id: 3, label: HEAD_UPARM, length: 0.21378828847575052, volume: 0.22668215907890568,
  height: 0.9554085155350979}
- {id: 4, label: LEG_A, length: 0.2569728154842643, volume: 0.2530896799408472, height: 0.2887861084063615}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

id: syn-1681
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.18828904454086173, volume: 0.09578742709008424,
  height: 0.680629112502006}
- {id: 1, label: BODY, length: 0.08725051070931317, volume: 0.23240440699935191, height: 0.679657269209508}
- {id: 2, label: HEAD_UPARM, length: 0.22416947358306813, volume: 0.20622164614387556,
  height: 0.9554665695910691}
- {id: 3, label: LEG_B, length: 0.2589605128571588, volume: 0.24095917044718082, height: 0.275101763907734}
- {id: 4, label: LEG_A, length: 0.24133045830959804, volume: 0.22462734931950745,
  height: 0.2981603609857688}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

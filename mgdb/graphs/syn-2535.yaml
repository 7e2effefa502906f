id: syn-2535
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.19327446307375543, volume: 0.12095988001499813,
  height: 0.9283253842077372}
- {id: 1, label: LEG_B, length: 0.25386827828651753, volume: 0.23614548181477316,
  height: 0.2905405405405405}
- {id: 2, label: BODY, length: 0.07558862356518013, volume: 0.1824521934758155, height: 0.6829954954954954}
- {id: 3, label: HEAD_UPARM, length: 0.22156828016857755, volume: 0.2233220847394076,
  height: 0.9471544715447155}
- {id: 4, label: LEG_A, length: 0.25570035490596943, volume: 0.23712035995500563,
  height: 0.2745830937320298}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

id: syn-2357
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02570748639151792, volume: 0.0014426727410782082,
  height: 0.9844444444444443}
- {id: 1, label: ARM_B, length: 0.16071161035937762, volume: 0.10668185269552014,
  height: 0.9165591397849463}
- {id: 2, label: UNLABELED, length: 0.02016583587695286, volume: 0.0008352315869400152,
  height: 0.9973333333333333}
- {id: 3, label: LEG_B, length: 0.2248616078945749, volume: 0.2463933181473045, height: 0.2755555555555556}
- {id: 4, label: BODY, length: 0.062024303580723285, volume: 0.1674259681093394, height: 0.6808888888888888}
- {id: 5, label: HEAD, length: 0.11636508404077157, volume: 0.13591495823842067, height: 0.9344}
- {id: 6, label: LEG_A, length: 0.2248616078945749, volume: 0.23507972665148066, height: 0.2755555555555556}
- {id: 7, label: ARM_A, length: 0.16530246396150702, volume: 0.1062262718299165, height: 0.8662626262626264}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]

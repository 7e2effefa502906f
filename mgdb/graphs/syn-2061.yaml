id: syn-2061
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1734526595678942, volume: 0.11065922633122105, height: 0.8418640183346067}
- {id: 1, label: LEG_B, length: 0.24172851195771422, volume: 0.24884138844225862,
  height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.07086797495895447, volume: 0.16277310129575334, height: 0.6696428571428571}
- {id: 3, label: HEAD, length: 0.0789704188044829, volume: 0.1133074813203443, height: 0.8953399541634834}
- {id: 4, label: UNLABELED, length: 0.012923801643846822, volume: 0.007850184432043886,
  height: 0.5584415584415584}
- {id: 5, label: ARM_A, length: 0.19364780442747673, volume: 0.15889529934739433,
  height: 0.7253628724216961}
- {id: 6, label: LEG_A, length: 0.22840882863963063, volume: 0.1976733188309846, height: 0.2549407114624505}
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
- [4, 5]
- [4, 6]
- [5, 6]

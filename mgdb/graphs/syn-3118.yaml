id: syn-3118
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1750622596947308, volume: 0.11588495886365235, height: 0.5866004962779157}
- {id: 1, label: LEG_B, length: 0.14655806853401523, volume: 0.08332747345475003,
  height: 0.1713527851458886}
- {id: 2, label: LEG_A, length: 0.082758986126149, volume: 0.17431966809647703, height: 0.4092307692307692}
- {id: 3, label: HEAD, length: 0.08820398196910499, volume: 0.12080725687363758, height: 0.8615384615384615}
- {id: 4, label: BODY, length: 0.060985044136290696, volume: 0.14408269460656775,
  height: 0.5846153846153846}
- {id: 5, label: UNLABELED, length: 0.012588046612388708, volume: 0.006891217213979325,
  height: 0.7076923076923076}
- {id: 6, label: LEG_A, length: 0.23536084932587886, volume: 0.24941987202025173,
  height: 0.24335664335664325}
- {id: 7, label: ARM_A, length: 0.19848276360144165, volume: 0.1052668588706842, height: 0.7886639676113362}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]

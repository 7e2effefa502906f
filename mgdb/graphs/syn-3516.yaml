id: syn-3516
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020600133097526264, volume: 0.0013835418671799807,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.015360837488797343, volume: 0.0008421559191530317,
  height: 0.7191358024691358}
- {id: 2, label: ARM_B, length: 0.18230773937763517, volume: 0.11014196342637152,
  height: 0.7921254587921255}
- {id: 3, label: LEG_B, length: 0.2105013372355305, volume: 0.23935274302213666, height: 0.27858293075684387}
- {id: 4, label: BODY, length: 0.06812613885071551, volume: 0.170837343599615, height: 0.6489197530864198}
- {id: 5, label: HEAD, length: 0.09420450523581386, volume: 0.12704523580365734, height: 0.8820987654320988}
- {id: 6, label: LEG_A, length: 0.22677639167346142, volume: 0.23814966313763233,
  height: 0.2505446623093681}
- {id: 7, label: ARM_A, length: 0.18212291704051994, volume: 0.11224735322425408,
  height: 0.8330084470435347}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]

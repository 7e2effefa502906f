id: syn-2827
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_l+knee_raised_r+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_l
  left_arm_pose: knee_raised_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18150740012841143, volume: 0.09692773691042839,
  height: 0.7896341463414632}
- {id: 1, label: LEG_B, length: 0.25789003443873687, volume: 0.26189961055819994,
  height: 0.2706703482129161}
- {id: 2, label: BODY, length: 0.08191607829766585, volume: 0.19526179143228042, height: 0.6957197513151603}
- {id: 3, label: HEAD, length: 0.0697118748186572, volume: 0.10763738641280833, height: 0.9134146341463416}
- {id: 4, label: LEG_A, length: 0.22448526086342555, volume: 0.24599740372133277,
  height: 0.45857118145649534}
- {id: 5, label: ARM_A, length: 0.18448935145310305, volume: 0.09227607096495025,
  height: 0.8336007702182284}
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

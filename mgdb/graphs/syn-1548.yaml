id: syn-1548
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.13029560923403924, volume: 0.06716226608561907,
  height: 0.13240857503152587}
- {id: 1, label: ARM_B, length: 0.19144493770775545, volume: 0.09177134068187644,
  height: 0.555304315055587}
- {id: 2, label: LEG_A, length: 0.10196983999776865, volume: 0.18290182004614203,
  height: 0.38797814207650266}
- {id: 3, label: BODY, length: 0.02165971449467378, volume: 0.023968213278646497,
  height: 0.7144808743169399}
- {id: 4, label: HEAD, length: 0.08506726360070817, volume: 0.11176621379133556, height: 0.8763661202185794}
- {id: 5, label: LOWBODY, length: 0.06837656174530257, volume: 0.17521148423481156,
  height: 0.5737704918032787}
- {id: 6, label: ARM_A, length: 0.1656367364863036, volume: 0.10317867213534991, height: 0.7802254098360656}
- {id: 7, label: LEG_A, length: 0.23554933673344863, volume: 0.2440399897462189, height: 0.23484559664506288}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 7]

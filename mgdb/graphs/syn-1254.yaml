id: syn-1254
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.025879959597074256, volume: 0.0005038206398522125,
  height: 0.984375}
- {id: 1, label: UNLABELED, length: 0.012939979798537119, volume: 0.001007641279704425,
  height: 0.96875}
- {id: 2, label: UNLABELED, length: 0.018756367989801098, volume: 0.0005038206398522125,
  height: 0.9765625}
- {id: 3, label: ARM_B, length: 0.15463514372946882, volume: 0.08942816357376773,
  height: 0.7756944444444447}
- {id: 4, label: LEG_B, length: 0.2050298252103175, volume: 0.2700478629607859, height: 0.21875000000000003}
- {id: 5, label: LOWBODY, length: 0.056873659235145174, volume: 0.15299353430178855,
  height: 0.5390625}
- {id: 6, label: LOWARM_A, length: 0.08956794146905085, volume: 0.05004618355865311,
  height: 0.8836805555555556}
- {id: 7, label: BODY, length: 0.014878775862291787, volume: 0.011335964396674784,
  height: 0.657986111111111}
- {id: 8, label: HEAD, length: 0.06253705867945814, volume: 0.06247375934167436, height: 0.780448717948718}
- {id: 9, label: LEG_A, length: 0.20423707072392017, volume: 0.2530859014190948, height: 0.21875000000000003}
- {id: 10, label: HEAD, length: 0.0727203340976277, volume: 0.0279620455117978, height: 0.8348214285714287}
- {id: 11, label: ARM_A, length: 0.08194388360730744, volume: 0.08061130237635401,
  height: 0.7208333333333333}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 9]
- [5, 7]
- [5, 9]
- [5, 11]
- [6, 8]
- [6, 10]
- [6, 11]
- [7, 8]
- [7, 11]
- [8, 10]
- [10, 11]

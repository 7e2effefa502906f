id: syn-0257
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1855321164490415, volume: 0.10327816677275621, height: 0.6703869047619048}
- {id: 1, label: LEG_B, length: 0.2531708911156974, volume: 0.2649586250795672, height: 0.23378191856452712}
- {id: 2, label: BODY, length: 0.07278236139606623, volume: 0.18523233609166137, height: 0.5955026455026454}
- {id: 3, label: HEAD, length: 0.07642010437651728, volume: 0.11107574793125399, height: 0.784920634920635}
- {id: 4, label: LEG_A, length: 0.22940639995635706, volume: 0.2393380012730745, height: 0.3881330309901739}
- {id: 5, label: ARM_A, length: 0.18268812670632067, volume: 0.09611712285168685,
  height: 0.8504464285714286}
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

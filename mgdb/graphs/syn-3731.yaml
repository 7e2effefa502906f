id: syn-3731
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.031021334249773422, volume: 0.0007190795781399808,
  height: 0.8072289156626509}
- {id: 1, label: ARM_B, length: 0.15752657664364672, volume: 0.10198945349952063,
  height: 0.824171686746988}
- {id: 2, label: LEG_B, length: 0.23254262141351328, volume: 0.24622483221476513,
  height: 0.26756080927483517}
- {id: 3, label: BODY, length: 0.06669396203892079, volume: 0.14759108341323107, height: 0.6633593196314671}
- {id: 4, label: HEAD, length: 0.08709446403850812, volume: 0.1317713326941515, height: 0.8909321496512366}
- {id: 5, label: LOWBODY, length: 0.012837659046782779, volume: 0.012523969319271334,
  height: 0.5568942436412315}
- {id: 6, label: ARM_A, length: 0.19352525005227925, volume: 0.16982262703739215,
  height: 0.7354975457385096}
- {id: 7, label: LEG_A, length: 0.2187581325165755, volume: 0.18935762224352828, height: 0.250281124497992}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]

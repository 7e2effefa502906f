id: syn-2428
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.028782945515057196, volume: 0.0006958404205968764,
  height: 0.6904109589041096}
- {id: 1, label: ARM_B, length: 0.15389133829425253, volume: 0.10398948507808875,
  height: 0.7876712328767121}
- {id: 2, label: UNLABELED, length: 0.018559366393733658, volume: 0.00046389361373125093,
  height: 0.714041095890411}
- {id: 3, label: LEG_B, length: 0.23137941363843262, volume: 0.252280810267512, height: 0.28310502283105027}
- {id: 4, label: LOWBODY, length: 0.06302828147171981, volume: 0.15532704499768052,
  height: 0.684931506849315}
- {id: 5, label: BODY, length: 0.018388398144855995, volume: 0.01144270913870419,
  height: 0.7876712328767123}
- {id: 6, label: HEAD, length: 0.07276268230656652, volume: 0.13313746714086902, height: 0.904109589041096}
- {id: 7, label: LEG_A, length: 0.23137941363843262, volume: 0.24122467914025048,
  height: 0.28310502283105027}
- {id: 8, label: ARM_A, length: 0.18182816059694895, volume: 0.10143807020256687,
  height: 0.8668188736681888}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]

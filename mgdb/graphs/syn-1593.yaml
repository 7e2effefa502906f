id: syn-1593
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_B, length: 0.18507778264957064, volume: 0.22672964712420116,
  height: 0.4931506849315068}
- {id: 1, label: ARM_B, length: 0.2151539254197498, volume: 0.10058349541539317, height: 0.7993335801554978}
- {id: 2, label: LOWBODY, length: 0.07261249532986964, volume: 0.1700472353431509,
  height: 0.7054794520547946}
- {id: 3, label: LEG_A, length: 0.2641047997685305, volume: 0.302167268685746, height: 0.2842465753424657}
- {id: 4, label: BODY, length: 0.013816496279491202, volume: 0.015976660183384273,
  height: 0.8082191780821918}
- {id: 5, label: HEAD, length: 0.07443147157297161, volume: 0.11016949152542373, height: 0.9109589041095889}
- {id: 6, label: ARM_A, length: 0.17480302897981667, volume: 0.07432620172270075,
  height: 0.8643393725143612}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]

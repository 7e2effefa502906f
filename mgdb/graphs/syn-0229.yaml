id: syn-0229
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r+t_pose+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
  left_arm_pose: t_pose
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.2345754994048835, volume: 0.237915288930877, height: 0.41269841269841273}
- {id: 1, label: ARM_B, length: 0.18906906099639018, volume: 0.10171626515509367,
  height: 0.8369773686229383}
- {id: 2, label: BODY, length: 0.07433968650493476, volume: 0.18579751220280272, height: 0.6331926863572431}
- {id: 3, label: HEAD, length: 0.07816761017764792, volume: 0.10974649661470634, height: 0.8345991561181435}
- {id: 4, label: LEG_A, length: 0.2588754639344943, volume: 0.26011651708392375, height: 0.2485782425243073}
- {id: 5, label: ARM_A, length: 0.16497267898164938, volume: 0.10470792001259643,
  height: 0.7753164556962026}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

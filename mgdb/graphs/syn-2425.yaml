id: syn-2425
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18736191563586382, volume: 0.10654957921697769,
  height: 0.8224043715846994}
- {id: 1, label: LEG_B, length: 0.2105212379675523, volume: 0.2654226125137212, height: 0.2724856003544528}
- {id: 2, label: BODY, length: 0.012590758400634982, volume: 0.02158799853640688,
  height: 0.6557377049180327}
- {id: 3, label: HEAD, length: 0.09619946943819155, volume: 0.12674716428832786, height: 0.8032786885245902}
- {id: 4, label: LOWBODY, length: 0.05057727650902719, volume: 0.08752286864251739,
  height: 0.5655737704918032}
- {id: 5, label: LEG_A, length: 0.23053342828247209, volume: 0.2821075740944018, height: 0.27955133735979293}
- {id: 6, label: ARM_A, length: 0.21221591376625804, volume: 0.11006220270764729,
  height: 0.7609289617486337}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]

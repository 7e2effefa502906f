id: syn-0380
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+squat+hands_on_hips+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: squat
  left_arm_pose: hands_on_hips
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18658498324271314, volume: 0.0979273054971463, height: 0.796055796055796}
- {id: 1, label: LEG_B, length: 0.2347182794685881, volume: 0.25863622709522377, height: 0.22096908939014195}
- {id: 2, label: BODY, length: 0.06973190944820301, volume: 0.1778311805346951, height: 0.5407407407407406}
- {id: 3, label: UNLABELED, length: 0.014494913357088248, volume: 0.0078101531991589075,
  height: 0.4126984126984126}
- {id: 4, label: HEAD, length: 0.08170685506886072, volume: 0.10904175428056473, height: 0.7925925925925927}
- {id: 5, label: ARM_A, length: 0.19972885154437206, volume: 0.13667768098528088,
  height: 0.5902777777777778}
- {id: 6, label: LEG_A, length: 0.2130342078701749, volume: 0.21207569840793034, height: 0.20987654320987645}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]

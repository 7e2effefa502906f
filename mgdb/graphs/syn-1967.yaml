id: syn-1967
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+squat+knee_raised_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: squat
  left_arm_pose: knee_raised_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.260267454217269, volume: 0.2610544971200709, height: 0.24726775956284155}
- {id: 1, label: ARM_B, length: 0.11960415620437136, volume: 0.09330970314576871,
  height: 0.6333045729076792}
- {id: 2, label: BODY, length: 0.06709984518135503, volume: 0.12086840939299956, height: 0.58932324506095}
- {id: 3, label: UNLABELED, length: 0.013899565942985066, volume: 0.0057598582188746125,
  height: 0.7049180327868853}
- {id: 4, label: HEAD_UPARM, length: 0.10186195607877008, volume: 0.15604785112981834,
  height: 0.8606557377049181}
- {id: 5, label: LEG_A, length: 0.25965952426104383, volume: 0.26247230837394775,
  height: 0.2468123861566485}
- {id: 6, label: ARM_A, length: 0.17760749811420562, volume: 0.10048737261852017,
  height: 0.6978922716627634}
edges:
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]

id: syn-1899
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.25923812629658843, volume: 0.2627776291142628, height: 0.24726775956284155}
- {id: 1, label: ARM_B, length: 0.1191311354888891, volume: 0.09392560877709391, height: 0.6333045729076792}
- {id: 2, label: BODY, length: 0.06683447299209601, volume: 0.12398537151012398, height: 0.58932324506095}
- {id: 3, label: UNLABELED, length: 0.013844594754391846, volume: 0.005797877085005797,
  height: 0.7049180327868853}
- {id: 4, label: HEAD_UPARM, length: 0.10145910372920398, volume: 0.15627508696815628,
  height: 0.8606557377049181}
- {id: 5, label: LEG_A, length: 0.2586326006335917, volume: 0.25483899741325483, height: 0.2468123861566485}
- {id: 6, label: ARM_A, length: 0.18085996610523905, volume: 0.1023994291321024, height: 0.7931533269045324}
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

id: syn-1109
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16547080582514753, volume: 0.13055555555555554,
  height: 0.5612763793541827}
- {id: 1, label: LEG_B, length: 0.16253203633540522, volume: 0.08349673202614379,
  height: 0.1630409356725146}
- {id: 2, label: LEG_A, length: 0.08689340225488035, volume: 0.17107843137254902,
  height: 0.42007797270955166}
- {id: 3, label: BODY, length: 0.057894964714424804, volume: 0.09411764705882353,
  height: 0.5813397129186603}
- {id: 4, label: HEAD_UPARM, length: 0.1063879104990136, volume: 0.15955882352941175,
  height: 0.8581011351909186}
- {id: 5, label: LEG_A, length: 0.25553685208277604, volume: 0.25759803921568625,
  height: 0.25115420129270544}
- {id: 6, label: ARM_A, length: 0.1652840282883525, volume: 0.10359477124183006, height: 0.7884615384615384}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]

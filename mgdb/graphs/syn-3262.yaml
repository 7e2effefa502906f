id: syn-3262
topology: ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.2332377587126611, volume: 0.10252205824939487, height: 0.8504287419950071}
- {id: 1, label: LOWARM_A, length: 0.0871352608558495, volume: 0.17857421722495512,
  height: 0.6812248995983936}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.11000634541837105, volume: 0.20410712891387525,
  height: 0.8913548932572396}
- {id: 3, label: LEG_B, length: 0.3187322120053699, volume: 0.289841492933552, height: 0.2848537005163511}
- {id: 4, label: LEG_A, length: 0.25088842300774844, volume: 0.22495510267822286,
  height: 0.4630339539978094}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

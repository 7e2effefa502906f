id: syn-3741
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.01751730579323522, volume: 0.0004041337105247965,
  height: 0.9794520547945206}
- {id: 1, label: UNLABELED, length: 0.021952915399382957, volume: 0.000808267421049593,
  height: 0.9794520547945206}
- {id: 2, label: ARM_A, length: 0.21277200491222267, volume: 0.12320304832284511,
  height: 0.7615697889670491}
- {id: 3, label: LEG_B, length: 0.22514627635500586, volume: 0.26297557877720684,
  height: 0.21819960861056747}
- {id: 4, label: BODY, length: 0.05842289949954096, volume: 0.13907972980774783, height: 0.5136986301369864}
- {id: 5, label: LEG_A, length: 0.23133187221104068, volume: 0.25015876681484905,
  height: 0.21819960861056747}
- {id: 6, label: HEAD_UPARM, length: 0.23285672582957176, volume: 0.2233704751457768,
  height: 0.7735159817351598}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]

id: syn-1650
topology: ARM+BODY_LEGS+HEAD_UPARMS_BODY/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+legs_together+hand_on_belly_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: legs_together
  left_arm_pose: hand_on_belly_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.28958110825216576, volume: 0.08585728952772073,
  height: 0.832342954159592}
- {id: 1, label: BODY_LEGS, length: 0.5615756762860201, volume: 0.7383213552361396,
  height: 0.3704453441295546}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.14884321546181414, volume: 0.1758213552361396,
  height: 0.894736842105263}
edges:
- [0, 1]
- [0, 2]
- [1, 2]

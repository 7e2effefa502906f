id: syn-3265
topology: ARM+BODY_LEGS+HEAD_BODY_ARMS/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+legs_together+hand_on_belly_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: legs_together
  left_arm_pose: hand_on_belly_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.3120754911649228, volume: 0.10494014244582511, height: 0.8218157181571816}
- {id: 1, label: BODY_LEGS, length: 0.5171978473919004, volume: 0.6872253371722988,
  height: 0.37250554323725055}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.1707266614431768, volume: 0.20783452038187605,
  height: 0.8841463414634146}
edges:
- [0, 1]
- [0, 2]
- [1, 2]

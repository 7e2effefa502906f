id: syn-1244
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+legs_together+hand_on_belly_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: legs_together
  left_arm_pose: hand_on_belly_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_A, length: 0.31412663689713605, volume: 0.11278943560057886,
  height: 0.8095034246575342}
- {id: 1, label: BODY_LEGS, length: 0.5067400166065139, volume: 0.6784551374819102,
  height: 0.3701033405431386}
- {id: 2, label: HEAD_UPARM, length: 0.17913334649635007, volume: 0.20875542691751084,
  height: 0.8767123287671234}
edges:
- [0, 1]
- [0, 2]
- [1, 2]

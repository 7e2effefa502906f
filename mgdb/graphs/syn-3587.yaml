id: syn-3587
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.044898132383900384, volume: 0.0016664682775860014,
  height: 0.8284566838783706}
- {id: 1, label: ARM_B, length: 0.16445140024347188, volume: 0.1008808475181526, height: 0.839859437751004}
- {id: 2, label: LEG_B, length: 0.20700549547881714, volume: 0.2176526603975717, height: 0.45754446356855993}
- {id: 3, label: BODY, length: 0.018314186131862246, volume: 0.012915129151291511,
  height: 0.7520080321285141}
- {id: 4, label: HEAD_UPARM, length: 0.09740543537883802, volume: 0.16408760861802163,
  height: 0.8855421686746987}
- {id: 5, label: LOWBODY, length: 0.060363778324802116, volume: 0.1257588382335436,
  height: 0.651220265678097}
- {id: 6, label: LEG_A, length: 0.25382442367689934, volume: 0.2646113557909773, height: 0.27247451343836876}
- {id: 7, label: ARM_A, length: 0.15373714838140895, volume: 0.1124270920128556, height: 0.6732113639744163}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [5, 6]
- [5, 7]

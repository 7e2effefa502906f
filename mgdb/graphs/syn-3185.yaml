id: syn-3185
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10998295615270376, volume: 0.08635328225305446,
  height: 0.6233333333333333}
- {id: 1, label: LEG_A, length: 0.2522364635493182, volume: 0.2609926140677849, height: 0.2451770451770452}
- {id: 2, label: LOWBODY, length: 0.05664667116729859, volume: 0.10409332505004486,
  height: 0.5764957264957264}
- {id: 3, label: BODY, length: 0.01593128784267409, volume: 0.0156692206806102, height: 0.6888888888888889}
- {id: 4, label: HEAD_UPARM, length: 0.1048902124959388, volume: 0.1661489611375716,
  height: 0.8538461538461539}
- {id: 5, label: LEG_A, length: 0.09898908234007495, volume: 0.17947125008628423,
  height: 0.40705128205128205}
- {id: 6, label: ARM_A, length: 0.19172417842783576, volume: 0.10913232553323668,
  height: 0.5870967741935482}
- {id: 7, label: LEG_B, length: 0.1695991480241557, volume: 0.07813902119141299, height: 0.15968169761273204}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]

id: syn-3596
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10936456008545643, volume: 0.11158442133215313,
  height: 0.636029411764706}
- {id: 1, label: LOWBODY, length: 0.05872538276210799, volume: 0.07794866120823192,
  height: 0.5850694444444444}
- {id: 2, label: LEG_A, length: 0.25343764507501737, volume: 0.26394113741978315,
  height: 0.24745934959349591}
- {id: 3, label: BODY, length: 0.022994355022581695, volume: 0.015434830714759904,
  height: 0.6966145833333333}
- {id: 4, label: LEG_A, length: 0.10246761582215078, volume: 0.1646381942907723, height: 0.4077380952380952}
- {id: 5, label: HEAD_UPARM, length: 0.10244405962156791, volume: 0.16646381942907723,
  height: 0.8666087962962962}
- {id: 6, label: ARM_A, length: 0.18278668989180516, volume: 0.1146271298959947, height: 0.5645032051282051}
- {id: 7, label: LEG_B, length: 0.16777969171931273, volume: 0.08536180570922772,
  height: 0.1674107142857143}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]

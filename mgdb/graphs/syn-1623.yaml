id: syn-1623
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: UNLABELED, length: 0.046665853224306025, volume: 0.004171934260429835,
  height: 0.5130784708249497}
- {id: 1, label: ARM_B, length: 0.08779226892439171, volume: 0.08394437420986092,
  height: 0.5095702419646081}
- {id: 2, label: BODY, length: 0.028878230238889628, volume: 0.04576485461441213,
  height: 0.603755868544601}
- {id: 3, label: LOWBODY, length: 0.06550232629003822, volume: 0.12541087231352718,
  height: 0.4863067292644757}
- {id: 4, label: HEAD_UPARM, length: 0.09855940088981027, volume: 0.1355246523388116,
  height: 0.7394366197183099}
- {id: 5, label: LEG_B, length: 0.24310482191467156, volume: 0.2522123893805309, height: 0.19615252490553073}
- {id: 6, label: ARM_A, length: 0.17006213154487784, volume: 0.07699115044247787,
  height: 0.8169014084507042}
- {id: 7, label: LEG_A, length: 0.25943496697301466, volume: 0.2759797724399494, height: 0.20646606914212542}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [5, 7]

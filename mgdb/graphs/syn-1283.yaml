id: syn-1283
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02899252227868625, volume: 0.0005061582588155897,
  height: 0.984375}
- {id: 1, label: UNLABELED, length: 0.014496261139343117, volume: 0.0010123165176311793,
  height: 0.96875}
- {id: 2, label: UNLABELED, length: 0.021012181830184246, volume: 0.0005061582588155897,
  height: 0.9765625}
- {id: 3, label: ARM_A, length: 0.1873054968034305, volume: 0.12257465834317531, height: 0.7659610215053764}
- {id: 4, label: LEG_B, length: 0.22968860337314007, volume: 0.2713008267251561, height: 0.21875000000000003}
- {id: 5, label: BODY, length: 0.05516053435849665, volume: 0.12645520499409482, height: 0.5243055555555556}
- {id: 6, label: LEG_A, length: 0.2288005049191146, volume: 0.2542601653450312, height: 0.21875000000000003}
- {id: 7, label: HEAD_UPARM, length: 0.23454389529760455, volume: 0.22338451155728026,
  height: 0.7912760416666664}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]

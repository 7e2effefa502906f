id: syn-2375
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.025492116553046035, volume: 0.0007970436924860517,
  height: 0.9840686274509803}
- {id: 1, label: ARM_B, length: 0.20468576948831047, volume: 0.10948481994058401,
  height: 0.7831253713606654}
- {id: 2, label: LEG_B, length: 0.221302114972039, volume: 0.26541554959785524, height: 0.24729102167182662}
- {id: 3, label: BODY, length: 0.06721529646733597, volume: 0.13926527063256286, height: 0.523109243697479}
- {id: 4, label: HEAD, length: 0.10139533009815166, volume: 0.12520831823780887, height: 0.7712418300653596}
- {id: 5, label: LEG_A, length: 0.224495531363262, volume: 0.2586044489529744, height: 0.2444356120826709}
- {id: 6, label: ARM_A, length: 0.15541384105785486, volume: 0.10122454894572856,
  height: 0.5814950980392156}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]

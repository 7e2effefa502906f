id: syn-2318
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.026334477745955678, volume: 0.0014380865879503482,
  height: 0.9588744588744588}
- {id: 1, label: ARM_B, length: 0.16700907208886637, volume: 0.10891613684529214,
  height: 0.8883928571428571}
- {id: 2, label: UNLABELED, length: 0.02065766944470424, volume: 0.0008325764456554646,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.23034585796662355, volume: 0.24545867393278836,
  height: 0.2683982683982684}
- {id: 4, label: LOWBODY, length: 0.059522932346234445, volume: 0.16477444747199516,
  height: 0.6623376623376622}
- {id: 5, label: BODY, length: 0.011353616602502854, volume: 0.010217983651226158,
  height: 0.7662337662337662}
- {id: 6, label: HEAD, length: 0.08849409507064097, volume: 0.12995761429003935, height: 0.8954203691045793}
- {id: 7, label: LEG_A, length: 0.23034585796662355, volume: 0.23478655767484105,
  height: 0.2683982683982684}
- {id: 8, label: ARM_A, length: 0.16593642076784826, volume: 0.10361792310021192,
  height: 0.8470418470418473}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]

id: syn-3570
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l+arm_raised_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
  left_arm_pose: arm_raised_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.04966748150828363, volume: 0.03890584784820734,
  height: 0.6112359550561797}
- {id: 1, label: ARM_B, length: 0.16807987246723946, volume: 0.13245944813551208,
  height: 0.5813804173354735}
- {id: 2, label: BODY, length: 0.0193062153784909, volume: 0.012809002214640569, height: 0.6338951310861423}
- {id: 3, label: LEG_B, length: 0.2198614866356327, volume: 0.2065601244987131, height: 0.21118488253319714}
- {id: 4, label: UNLABELED, length: 0.008826455658711133, volume: 0.004548991440713474,
  height: 0.4307116104868913}
- {id: 5, label: LOWBODY, length: 0.06845657274877345, volume: 0.1295265457592626,
  height: 0.522940074906367}
- {id: 6, label: LOWBODY, length: 0.012064308706772534, volume: 0.011911174956605016,
  height: 0.6279650436953808}
- {id: 7, label: HEAD, length: 0.08362888661204458, volume: 0.12515711977015623, height: 0.7415730337078651}
- {id: 8, label: LEG_A, length: 0.2173701390237952, volume: 0.23888190578799304, height: 0.2329119850187266}
- {id: 9, label: ARM_A, length: 0.15273858126025644, volume: 0.09923983958819656,
  height: 0.8202247191011235}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]

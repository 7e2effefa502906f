id: syn-0595
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.20828688525109543, volume: 0.10514665190924183,
  height: 0.689516129032258}
- {id: 1, label: LOWBODY, length: 0.07519660087844628, volume: 0.16015495296070834,
  height: 0.6171875}
- {id: 2, label: BODY, length: 0.015470847896304056, volume: 0.010071942446043166,
  height: 0.7343749999999999}
- {id: 3, label: HEAD_UPARM, length: 0.10107992023804245, volume: 0.16170448256779194,
  height: 0.8749999999999999}
- {id: 4, label: LEG_B, length: 0.25194344030697313, volume: 0.2484781405644715, height: 0.2574013157894736}
- {id: 5, label: ARM_A, length: 0.09402178743774538, volume: 0.09363586054233537,
  height: 0.6801470588235294}
- {id: 6, label: LEG_A, length: 0.25400051799139317, volume: 0.22080796900940786,
  height: 0.2572408536585365}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]

id: syn-1860
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18756809085661938, volume: 0.10247949467332892,
  height: 0.7048309178743961}
- {id: 1, label: BODY, length: 0.07441358062028205, volume: 0.16102573772037335, height: 0.629744651483782}
- {id: 2, label: LEG_B, length: 0.2594911464037972, volume: 0.24238710285660411, height: 0.25615366919714744}
- {id: 3, label: UNLABELED, length: 0.014335592451061006, volume: 0.00933345903648534,
  height: 0.7391304347826088}
- {id: 4, label: HEAD_UPARM, length: 0.09211795339736728, volume: 0.16460827755255963,
  height: 0.8768115942028988}
- {id: 5, label: ARM_A, length: 0.12378201928890352, volume: 0.08626378806448572,
  height: 0.6846100759144237}
- {id: 6, label: LEG_A, length: 0.2482916169819697, volume: 0.23390214009616292, height: 0.2734069473199908}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]

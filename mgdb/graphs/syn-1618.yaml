id: syn-1618
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together+reach_side_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.24385460864548544, volume: 0.09106130860381248,
  height: 0.5727126805778491}
- {id: 1, label: BODY_LEGS, length: 0.4289943027603661, volume: 0.7165121071612571,
  height: 0.31633535004321517}
- {id: 2, label: UNLABELED, length: 0.016153383256081955, volume: 0.006439979392065946,
  height: 0.6853932584269663}
- {id: 3, label: HEAD, length: 0.10014481537689669, volume: 0.09917568263781557, height: 0.7752808988764043}
- {id: 4, label: ARM_A, length: 0.2108528899611697, volume: 0.08681092220504895, height: 0.8430840759395584}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]

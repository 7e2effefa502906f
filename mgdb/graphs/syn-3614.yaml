id: syn-3614
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_r+knee_raised_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_r
  left_arm_pose: knee_raised_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.028037210796976478, volume: 0.002545763122802764,
  height: 0.9071134626690184}
- {id: 1, label: ARM_B, length: 0.1520375222543362, volume: 0.09879985452782156, height: 0.8564171810699588}
- {id: 2, label: UNLABELED, length: 0.018720179464535063, volume: 0.0010304279306582616,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.21511277518620384, volume: 0.24190811007394836,
  height: 0.2505446623093681}
- {id: 4, label: LOWBODY, length: 0.06444757070333999, volume: 0.15783731361377137,
  height: 0.6493055555555556}
- {id: 5, label: HEAD, length: 0.08479630284555516, volume: 0.13486483210086073, height: 0.8879142300194933}
- {id: 6, label: BODY, length: 0.052083456651633296, volume: 0.03194326585040611,
  height: 0.7525720164609054}
- {id: 7, label: LEG_A, length: 0.19728732378473562, volume: 0.23924112013577406,
  height: 0.27858293075684387}
- {id: 8, label: ARM_A, length: 0.14513468933612123, volume: 0.09122317856709905,
  height: 0.8072481083233771}
- {id: 9, label: UNLABELED, length: 0.030548227749541742, volume: 0.00042429385380046063,
  height: 0.7901234567901235}
- {id: 10, label: UNLABELED, length: 0.011794741227021182, volume: 0.0001818402230573403,
  height: 0.7777777777777777}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 8]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]

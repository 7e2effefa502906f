id: syn-3536
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+t_pose+rest+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: t_pose
  left_arm_pose: rest
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19385724886611305, volume: 0.10828749103085386,
  height: 0.9067850348763473}
- {id: 1, label: LEG_B, length: 0.24734558148998842, volume: 0.25597943075819185,
  height: 0.2676365840721376}
- {id: 2, label: BODY, length: 0.07471494349953117, volume: 0.17328390337239893, height: 0.6749350342546658}
- {id: 3, label: HEAD, length: 0.08769389029562556, volume: 0.12192059315953122, height: 0.8969210174029452}
- {id: 4, label: ARM_A, length: 0.15501475575668028, volume: 0.10900502272183689,
  height: 0.7639446675591254}
- {id: 5, label: LEG_A, length: 0.2413735800920616, volume: 0.23152355895718726, height: 0.2621254247760272}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]

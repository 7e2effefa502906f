id: syn-0759
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+t_pose+reach_side_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: t_pose
  left_arm_pose: reach_side_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.1778014855854861, volume: 0.10698762955533268, height: 0.6821799307958477}
- {id: 1, label: HEAD, length: 0.08204619942882144, volume: 0.1182436197481333, height: 0.7810924369747899}
- {id: 2, label: BODY, length: 0.08268449489253894, volume: 0.20929455031761957, height: 0.588888888888889}
- {id: 3, label: LEG_B, length: 0.2460042506192176, volume: 0.23358965786247635, height: 0.2317988064791133}
- {id: 4, label: ARM_A, length: 0.15865538554884184, volume: 0.08804190348824252,
  height: 0.852262443438914}
- {id: 5, label: LEG_A, length: 0.2528081839250941, volume: 0.24384263902819572, height: 0.23687943262411335}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

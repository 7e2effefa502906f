id: syn-0763
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09078496188496174, volume: 0.08313315926892952,
  height: 0.4857349223546408}
- {id: 1, label: LEG_B, length: 0.23056310402626504, volume: 0.2280939947780679, height: 0.19690693178679924}
- {id: 2, label: ARM_A, length: 0.04428950696293329, volume: 0.06986945169712795,
  height: 0.5620389000670691}
- {id: 3, label: HEAD_UPARM, length: 0.09901140157559205, volume: 0.1395300261096606,
  height: 0.7042253521126761}
- {id: 4, label: BODY, length: 0.0558401565894384, volume: 0.10088772845953005, height: 0.4501825769431404}
- {id: 5, label: LEG_A, length: 0.2652114388819745, volume: 0.2966057441253264, height: 0.21536053930420127}
- {id: 6, label: ARM_A, length: 0.21429943007883506, volume: 0.0818798955613577, height: 0.8089201877934271}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]

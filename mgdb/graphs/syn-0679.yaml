id: syn-0679
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.23676105609860124, volume: 0.23616352201257865,
  height: 0.2476190476190477}
- {id: 1, label: ARM_B, length: 0.10401809055337335, volume: 0.09287211740041931,
  height: 0.6432748538011696}
- {id: 2, label: LOWBODY, length: 0.08632427307689917, volume: 0.13522012578616355,
  height: 0.5798470535312641}
- {id: 3, label: LEG_A, length: 0.25828550167182684, volume: 0.28490566037735854,
  height: 0.2676563202878992}
- {id: 4, label: BODY, length: 0.017756761663793398, volume: 0.014884696016771493,
  height: 0.7173489278752436}
- {id: 5, label: HEAD_UPARM, length: 0.09802949375917154, volume: 0.14947589098532496,
  height: 0.868421052631579}
- {id: 6, label: ARM_A, length: 0.1988248231763346, volume: 0.08647798742138366, height: 0.8070175438596492}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]

id: syn-2884
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.19027854510363942, volume: 0.08913881078829533,
  height: 0.6908875338753389}
- {id: 1, label: BODY, length: 0.08835415366077179, volume: 0.18056857232114967, height: 0.6893631436314364}
- {id: 2, label: HEAD_UPARM, length: 0.08420409530517224, volume: 0.150057273768614,
  height: 0.9020803443328551}
- {id: 3, label: LEG_B, length: 0.2481632471444732, volume: 0.2519004477767365, height: 0.4124661246612466}
- {id: 4, label: ARM_A, length: 0.12138832844090683, volume: 0.09653233364573573,
  height: 0.7286585365853656}
- {id: 5, label: LEG_A, length: 0.26761163034503643, volume: 0.23180256169946897,
  height: 0.27059364933271973}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]

id: syn-1239
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.11027162997810244, volume: 0.08179465056082831,
  height: 0.6293532338308457}
- {id: 1, label: LOWBODY, length: 0.07633483341111393, volume: 0.04305435720448663,
  height: 0.7367330016583747}
- {id: 2, label: ARM_A, length: 0.07570024767538883, volume: 0.05383951682484901,
  height: 0.8017604286261003}
- {id: 3, label: BODY, length: 0.0150107631388399, volume: 0.011302847282139775, height: 0.7794361525704809}
- {id: 4, label: HEAD_UPARM, length: 0.07248659627442218, volume: 0.14900776531492665,
  height: 0.8948590381426202}
- {id: 5, label: LOWBODY, length: 0.06226703690655596, volume: 0.09594477998274374,
  height: 0.6558118498417006}
- {id: 6, label: LEG_B, length: 0.258016544165604, volume: 0.23132010353753238, height: 0.2743425728500355}
- {id: 7, label: ARM_A, length: 0.01622757770735913, volume: 0.03080241587575496,
  height: 0.759535655058043}
- {id: 8, label: LEG_A, length: 0.23639611233346053, volume: 0.22226056945642797,
  height: 0.27686567164179104}
- {id: 9, label: ARM_B, length: 0.07728865840915335, volume: 0.08067299396031062,
  height: 0.6965174129353232}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [0, 8]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [5, 9]
- [6, 8]
- [7, 9]

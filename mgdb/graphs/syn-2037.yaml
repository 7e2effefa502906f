id: syn-2037
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1726110688148083, volume: 0.11053815863491467, height: 0.7088744588744588}
- {id: 1, label: LEG_B, length: 0.26350952130018973, volume: 0.24920307519219953,
  height: 0.4043088694251485}
- {id: 2, label: BODY, length: 0.01528917426651157, volume: 0.015094693418338648,
  height: 0.7676767676767677}
- {id: 3, label: HEAD_UPARM, length: 0.09724674272798904, volume: 0.16913557097318582,
  height: 0.8955946014769544}
- {id: 4, label: LOWBODY, length: 0.08209302880320747, volume: 0.16210388149259328,
  height: 0.6620490620490619}
- {id: 5, label: LEG_A, length: 0.2704814908568041, volume: 0.22098256141008815, height: 0.25117059810937364}
- {id: 6, label: ARM_A, length: 0.09876897323048985, volume: 0.07294205887867992,
  height: 0.718105423987777}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]

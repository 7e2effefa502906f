id: syn-0193
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17723694622108668, volume: 0.09891304347826087,
  height: 0.7442922374429224}
- {id: 1, label: LEG_B, length: 0.2614941585582021, volume: 0.24301242236024842, height: 0.40288022479803315}
- {id: 2, label: BODY, length: 0.02066821589488234, volume: 0.02158385093167702, height: 0.773972602739726}
- {id: 3, label: HEAD_UPARM, length: 0.09128980868584982, volume: 0.1546583850931677,
  height: 0.8972602739726028}
- {id: 4, label: LEG_A, length: 0.2802068210878938, volume: 0.24316770186335404, height: 0.26891006551518754}
- {id: 5, label: LOWBODY, length: 0.07671030685137901, volume: 0.15077639751552796,
  height: 0.6643835616438356}
- {id: 6, label: ARM_A, length: 0.09239374270070633, volume: 0.08788819875776398,
  height: 0.714041095890411}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]

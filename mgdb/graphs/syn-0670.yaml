id: syn-0670
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.23231577559631852, volume: 0.23593978674472088,
  height: 0.20455486542443072}
- {id: 1, label: ARM_B, length: 0.10439369430304205, volume: 0.08802007108509305,
  height: 0.5317028985507246}
- {id: 2, label: BODY, length: 0.08628925078994283, volume: 0.1310892745139034, height: 0.47937569676700104}
- {id: 3, label: HEAD_UPARM, length: 0.10674910994341548, volume: 0.15816433200919924,
  height: 0.7092924126172209}
- {id: 4, label: LEG_A, length: 0.257301377424118, volume: 0.2825632448254234, height: 0.2214790040876998}
- {id: 5, label: ARM_A, length: 0.21295079194316305, volume: 0.10422329082166006,
  height: 0.7898550724637681}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

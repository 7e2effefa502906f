id: syn-0663
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1906760969556526, volume: 0.12277968214397007, height: 0.4847020933977455}
- {id: 1, label: LEG_B, length: 0.13864437236831065, volume: 0.0796717565181261, height: 0.14070048309178748}
- {id: 2, label: LEG_A, length: 0.08374497449439026, volume: 0.17045808663134934,
  height: 0.34225195094760313}
- {id: 3, label: BODY, length: 0.07365677170657095, volume: 0.1558117793705204, height: 0.4865424430641822}
- {id: 4, label: HEAD, length: 0.09190885289696232, volume: 0.1223641840656487, height: 0.7164855072463768}
- {id: 5, label: LEG_A, length: 0.23211541131100724, volume: 0.2535577022956269, height: 0.21739130434782614}
- {id: 6, label: ARM_A, length: 0.18925352026710596, volume: 0.0953568089747585, height: 0.7971014492753623}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]

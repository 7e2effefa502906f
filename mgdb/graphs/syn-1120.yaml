id: syn-1120
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_r+arm_raised_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_r
  left_arm_pose: arm_raised_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1901619851301939, volume: 0.11058823529411764, height: 0.8162698412698413}
- {id: 1, label: LEG_B, length: 0.24233524882072302, volume: 0.23494553376906316,
  height: 0.22165532879818584}
- {id: 2, label: LOWBODY, length: 0.08322706315877008, volume: 0.2138562091503268,
  height: 0.5595238095238095}
- {id: 3, label: BODY, length: 0.016901664896784036, volume: 0.017429193899782133,
  height: 0.6693121693121693}
- {id: 4, label: HEAD, length: 0.07210068469269237, volume: 0.11816993464052288, height: 0.7675736961451247}
- {id: 5, label: LEG_A, length: 0.23780308013040233, volume: 0.21786492374727667,
  height: 0.23214285714285715}
- {id: 6, label: ARM_A, length: 0.15747027317043438, volume: 0.08714596949891068,
  height: 0.8450911228689009}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]

id: syn-1852
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.2618743828072797, volume: 0.2285768754170241, height: 0.2934472934472933}
- {id: 1, label: BODY_ARM, length: 0.11895936916237543, volume: 0.24687827661805356,
  height: 0.6725146198830408}
- {id: 2, label: HEAD_UPARM, length: 0.09995328670597152, volume: 0.17538842817653225,
  height: 0.8933333333333332}
- {id: 3, label: LEG_A, length: 0.3227228216037676, volume: 0.2423029263177962, height: 0.25711583924349873}
- {id: 4, label: ARM_A, length: 0.1964901397206057, volume: 0.10685349347059385, height: 0.8431372549019609}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

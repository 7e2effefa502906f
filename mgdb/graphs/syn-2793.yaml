id: syn-2793
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r+arm_raised_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
  left_arm_pose: arm_raised_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17754481243759493, volume: 0.09050397877984083,
  height: 0.572250280583614}
- {id: 1, label: BODY, length: 0.07960661555485932, volume: 0.19469496021220156, height: 0.5709876543209876}
- {id: 2, label: HEAD, length: 0.07573428548239282, volume: 0.11267904509283819, height: 0.7471776589423648}
- {id: 3, label: LEG_B, length: 0.23155578125832157, volume: 0.25156498673740046,
  height: 0.3416386083052749}
- {id: 4, label: ARM_A, length: 0.1858558565007845, volume: 0.10503978779840847, height: 0.8196833196833196}
- {id: 5, label: LEG_A, length: 0.24970264876604686, volume: 0.24551724137931033,
  height: 0.22412807318467692}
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

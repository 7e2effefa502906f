id: syn-1072
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.0824000334191873, volume: 0.02201642495194828, height: 0.9377777777777777}
- {id: 1, label: ARM_B, length: 0.08785185497275082, volume: 0.09094880307531017,
  height: 0.8408888888888887}
- {id: 2, label: LOWARM_A, length: 0.08259512611933544, volume: 0.044120216669578896,
  height: 0.9766666666666666}
- {id: 3, label: LEG_B, length: 0.20680742992985013, volume: 0.23047352786999828,
  height: 0.40493827160493834}
- {id: 4, label: HEAD, length: 0.07843126505524078, volume: 0.08256159356980605, height: 0.8791111111111113}
- {id: 5, label: BODY, length: 0.07340934313882617, volume: 0.17543246549012756, height: 0.6669629629629629}
- {id: 6, label: LEG_A, length: 0.2264481092661671, volume: 0.2502184169142059, height: 0.26824691358024677}
- {id: 7, label: ARM_A, length: 0.16205683809864233, volume: 0.104228551459025, height: 0.82989898989899}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]

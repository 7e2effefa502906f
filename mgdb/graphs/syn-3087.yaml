id: syn-3087
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1972656139878656, volume: 0.09818617898366062, height: 0.7442269076305221}
- {id: 1, label: LOWBODY, length: 0.04345311720766591, volume: 0.07502623294858342,
  height: 0.6566265060240964}
- {id: 2, label: BODY, length: 0.03882677765005869, volume: 0.05861190226352871, height: 0.7475616752725187}
- {id: 3, label: LEG_B, length: 0.2984854136484511, volume: 0.30100434717433666, height: 0.280029207740051}
- {id: 4, label: HEAD_UPARM, length: 0.09322311989918229, volume: 0.1661669914555539,
  height: 0.8973672467648371}
- {id: 5, label: ARM_A, length: 0.10439726331773254, volume: 0.08394543546694648,
  height: 0.7169731557810186}
- {id: 6, label: LEG_A, length: 0.2243486942890439, volume: 0.21705891170739022, height: 0.4596924282495836}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]

id: syn-3096
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1136104958563579, volume: 0.08540580789277738, height: 0.7171845275840202}
- {id: 1, label: LEG_B, length: 0.26648499498224526, volume: 0.23544303797468355,
  height: 0.4130808950086058}
- {id: 2, label: BODY, length: 0.06824377906149395, volume: 0.11161578555472823, height: 0.6396495071193865}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.1327267354764408, volume: 0.2501861504095309,
  height: 0.8609437751004015}
- {id: 4, label: LEG_A, length: 0.30532349876710413, volume: 0.23767684288905436,
  height: 0.2677881336667424}
- {id: 5, label: ARM_A, length: 0.1136104958563579, volume: 0.07967237527922562, height: 0.7171845275840202}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

id: syn-3678
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.22252374265613933, volume: 0.1385375255993254, height: 0.6816982214572577}
- {id: 1, label: HEAD_UPARM, length: 0.11456511481030612, volume: 0.18052041922659923,
  height: 0.885140562248996}
- {id: 2, label: LEG_B, length: 0.28088476920295585, volume: 0.2562341886519697, height: 0.40115005476451254}
- {id: 3, label: ARM_A, length: 0.09519686767080707, volume: 0.2055174075412601, height: 0.6568496207050425}
- {id: 4, label: LEG_A, length: 0.28682950565979176, volume: 0.2191904589808457, height: 0.26048192771084333}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]

id: syn-2805
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.27256506652961493, volume: 0.23383754662246165,
  height: 0.4587441619097041}
- {id: 1, label: BODY_ARM, length: 0.10654206512848789, volume: 0.26160381268130956,
  height: 0.6951219512195121}
- {id: 2, label: HEAD_UPARM, length: 0.09549969248670603, volume: 0.1592416079569001,
  height: 0.9024390243902439}
- {id: 3, label: LEG_A, length: 0.3096388813323913, volume: 0.25880646498135096, height: 0.27059364933271973}
- {id: 4, label: ARM_A, length: 0.2157542945227999, volume: 0.08651056775797761, height: 0.6910569105691059}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

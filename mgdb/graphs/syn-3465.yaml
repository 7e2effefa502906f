id: syn-3465
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.1911753310903865, volume: 0.11377171977650886, height: 0.7528043207312005}
- {id: 1, label: LEG_B, length: 0.28778211570744594, volume: 0.24946276171179468,
  height: 0.3976837582889698}
- {id: 2, label: BODY_ARM, length: 0.10893366102978183, volume: 0.21200957819119545,
  height: 0.6682284694332887}
- {id: 3, label: HEAD_UPARM, length: 0.11800544137090452, volume: 0.19211641186222142,
  height: 0.8855421686746987}
- {id: 4, label: LEG_A, length: 0.29410345080148126, volume: 0.23263952845827962,
  height: 0.26056224899598396}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

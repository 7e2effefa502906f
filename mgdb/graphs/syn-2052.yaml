id: syn-2052
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.18129610264662782, volume: 0.10384690110744123,
  height: 0.8279970215934476}
- {id: 1, label: LEG_B, length: 0.2227907796224669, volume: 0.23897415970468236, height: 0.442174913693901}
- {id: 2, label: BODY, length: 0.08133285061167404, volume: 0.1738877015737323, height: 0.6653481012658228}
- {id: 3, label: HEAD_UPARM, length: 0.2594625046503748, volume: 0.22809403536040412,
  height: 0.8955022892539726}
- {id: 4, label: LEG_A, length: 0.2551177624688564, volume: 0.25519720225374004, height: 0.2571357656986845}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

id: syn-3685
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_r+upper_arm_on_body_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17426117836018357, volume: 0.09839539812291855,
  height: 0.8388252977222801}
- {id: 1, label: HEAD_UPARM, length: 0.09614421613574144, volume: 0.1483499848622464,
  height: 0.7791716447630427}
- {id: 2, label: LEG_B, length: 0.2731310963648864, volume: 0.2428701180744777, height: 0.21807576077025786}
- {id: 3, label: BODY, length: 0.014634140087337892, volume: 0.012231304874356643,
  height: 0.6678614097968937}
- {id: 4, label: LOWBODY, length: 0.09057056930615726, volume: 0.16209506509234028,
  height: 0.5694707990723172}
- {id: 5, label: ARM_A, length: 0.10635987011412301, volume: 0.10342113230396607,
  height: 0.6164874551971326}
- {id: 6, label: LEG_A, length: 0.24489892963157045, volume: 0.2326369966696942, height: 0.23735563520509761}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]

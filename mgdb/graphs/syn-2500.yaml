id: syn-2500
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+rest
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_A, length: 0.16527913710538444, volume: 0.09444651509504286,
  height: 0.7179487179487178}
- {id: 1, label: BODY, length: 0.08661527851368428, volume: 0.1986582184122251, height: 0.6546003016591251}
- {id: 2, label: LEG_B, length: 0.24158468647353393, volume: 0.23108460678345136,
  height: 0.26050190943807955}
- {id: 3, label: HEAD_UPARM, length: 0.26709295903658203, volume: 0.24629146477823333,
  height: 0.891025641025641}
- {id: 4, label: LEG_A, length: 0.23942793887081523, volume: 0.22951919493104736,
  height: 0.2756410256410256}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

id: syn-1462
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.28161741134248947, volume: 0.2250558695937952, height: 0.27634611355541583}
- {id: 1, label: BODY_ARM, length: 0.1090506819571332, volume: 0.2646246877875641,
  height: 0.6824324324324325}
- {id: 2, label: HEAD_UPARM, length: 0.09627818652262371, volume: 0.17352438543446827,
  height: 0.905105105105105}
- {id: 3, label: LEG_A, length: 0.30594796560981125, volume: 0.23728145129486003,
  height: 0.2608778991757714}
- {id: 4, label: ARM_A, length: 0.20710575456794236, volume: 0.09951360588931248,
  height: 0.8508053508053508}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

id: syn-1584
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r+knee_raised_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
  left_arm_pose: knee_raised_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16739750435802497, volume: 0.10030195615071551,
  height: 0.6980056980056981}
- {id: 1, label: LEG_B, length: 0.23625274521983944, volume: 0.2460286201916765, height: 0.3986866791744841}
- {id: 2, label: BODY, length: 0.09042987180034304, volume: 0.21189444663253248, height: 0.6737891737891739}
- {id: 3, label: LEG_A, length: 0.2568691541528003, volume: 0.24051463830904554, height: 0.25384615384615383}
- {id: 4, label: HEAD, length: 0.08286732854559288, volume: 0.10844164369174215, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.16618339592339937, volume: 0.09281869502428779,
  height: 0.7554945054945055}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]

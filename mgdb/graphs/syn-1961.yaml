id: syn-1961
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_r+walk_r+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_r
  left_arm_pose: walk_r
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.29191680255082586, volume: 0.24756297654666537,
  height: 0.4571805006587616}
- {id: 1, label: BODY_ARM, length: 0.10877858131489034, volume: 0.21957340025094105,
  height: 0.6878023936847468}
- {id: 2, label: HEAD_UPARM, length: 0.09642676322515342, volume: 0.18096708811890744,
  height: 0.8961038961038961}
- {id: 3, label: ARM_A, length: 0.18784972980655698, volume: 0.10124505356625808,
  height: 0.6859925788497215}
- {id: 4, label: LEG_A, length: 0.31502812310257333, volume: 0.25065148151722805,
  height: 0.25748917748917755}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]

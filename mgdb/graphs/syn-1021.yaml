id: syn-1021
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.27138460455494584, volume: 0.23612972393460194,
  height: 0.41103603603603606}
- {id: 1, label: BODY_ARM, length: 0.1040390704518487, volume: 0.21727865630304655,
  height: 0.6824324324324325}
- {id: 2, label: LEG_A, length: 0.30483806421831655, volume: 0.26123470025909046,
  height: 0.27849588719153934}
- {id: 3, label: HEAD_UPARM, length: 0.11082464223754637, volume: 0.1798445456982042,
  height: 0.891891891891892}
- {id: 4, label: ARM_A, length: 0.20891361853734264, volume: 0.10551237380505672,
  height: 0.8411138411138412}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

id: syn-3504
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.18892203112571035, volume: 0.12397144240077447,
  height: 0.8061002178649237}
- {id: 1, label: LEG_B, length: 0.2712747865670173, volume: 0.26948209099709586, height: 0.27928141817030705}
- {id: 2, label: BODY, length: 0.07707530611308001, volume: 0.15591723136495644, height: 0.6970164609053499}
- {id: 3, label: HEAD_UPARM, length: 0.24067717918821158, volume: 0.22495159728944825,
  height: 0.9388203017832648}
- {id: 4, label: LEG_A, length: 0.22205069700598074, volume: 0.2256776379477251, height: 0.4689398393102096}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]

id: syn-3475
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1748854598244353, volume: 0.11420781581338989, height: 0.7528043207312005}
- {id: 1, label: LEG_B, length: 0.2577105185043862, volume: 0.2471372311420782, height: 0.3976837582889698}
- {id: 2, label: BODY, length: 0.09569253651560342, volume: 0.15758860951226902, height: 0.6628868414835816}
- {id: 3, label: HEAD_UPARM, length: 0.10301720047292404, volume: 0.16273856407149348,
  height: 0.8909321496512366}
- {id: 4, label: ARM_A, length: 0.10489062744267194, volume: 0.08815510451378371,
  height: 0.7207654145995747}
- {id: 5, label: LEG_A, length: 0.2638036572399792, volume: 0.23017267494698576, height: 0.26056224899598396}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]

id: syn-0174
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.19081901249866332, volume: 0.09725223834516826,
  height: 0.7428774928774929}
- {id: 1, label: LEG_B, length: 0.28850116812850707, volume: 0.21503550478542757,
  height: 0.26422764227642276}
- {id: 2, label: BODY_ARM, length: 0.12232862965829978, volume: 0.27493053411546775,
  height: 0.6602366255144032}
- {id: 3, label: LEG_A, length: 0.30227387916742393, volume: 0.24652670577338687,
  height: 0.25966183574879215}
- {id: 4, label: HEAD_UPARM, length: 0.09607731054710583, volume: 0.16625501698054956,
  height: 0.8955439814814815}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

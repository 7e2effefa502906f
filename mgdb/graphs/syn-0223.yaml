id: syn-0223
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.18354968750951475, volume: 0.10943683409436834,
  height: 0.8150793650793652}
- {id: 1, label: LEG_B, length: 0.25120325979516567, volume: 0.23668188736681886,
  height: 0.4205128205128207}
- {id: 2, label: BODY, length: 0.09072840416157174, volume: 0.21232876712328766, height: 0.7148459383753502}
- {id: 3, label: LEG_A, length: 0.2687179916833683, volume: 0.23394216133942158, height: 0.2804347826086956}
- {id: 4, label: HEAD_UPARM, length: 0.2058006568503796, volume: 0.20761035007610348,
  height: 0.9602721088435374}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

id: syn-2133
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09882704911520375, volume: 0.1462857984245012,
  height: 0.908450704225352}
- {id: 1, label: LEG_B, length: 0.3177817181804346, volume: 0.26238680703820955, height: 0.2639314145744029}
- {id: 2, label: BODY_ARM, length: 0.10815218364814395, volume: 0.25274239858646835,
  height: 0.6971830985915494}
- {id: 3, label: LEG_A, length: 0.28089981859175345, volume: 0.25377309872634907,
  height: 0.48162143593266915}
- {id: 4, label: ARM_A, length: 0.1943392304644643, volume: 0.08481189722447177, height: 0.8450704225352111}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]

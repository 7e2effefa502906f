id: syn-1498
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_A, length: 0.24243302552684054, volume: 0.09405204460966543,
  height: 0.8263367211665926}
- {id: 1, label: BODY_LEGS, length: 0.46419667549074567, volume: 0.7154894671623298,
  height: 0.3993048456348394}
- {id: 2, label: HEAD_UPARM, length: 0.2933702989824138, volume: 0.19045848822800496,
  height: 0.9657534246575342}
edges:
- [0, 1]
- [0, 2]
- [1, 2]

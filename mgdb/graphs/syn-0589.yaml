id: syn-0589
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: legs_together
nodes:
- {id: 0, label: BODY_LEGS, length: 0.5194270601216444, volume: 0.7205051512130277,
  height: 0.3773972602739726}
- {id: 1, label: HEAD_UPARM, length: 0.14964698544520133, volume: 0.1713747645951036,
  height: 0.8904109589041096}
- {id: 2, label: ARM_A, length: 0.33092595443315426, volume: 0.10812008419186886,
  height: 0.8436744560838032}
edges:
- [0, 1]
- [0, 2]
- [1, 2]

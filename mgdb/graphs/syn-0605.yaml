id: syn-0605
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_A, length: 0.2962255341304853, volume: 0.10358255451713397, height: 0.7503805175038052}
- {id: 1, label: BODY_LEGS, length: 0.5468984711411526, volume: 0.724076546506453,
  height: 0.3773972602739726}
- {id: 2, label: HEAD_UPARM, length: 0.156875994728362, volume: 0.172340898976413,
  height: 0.8904109589041096}
edges:
- [0, 1]
- [0, 2]
- [1, 2]

id: syn-0225
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_A, length: 0.25527664259216165, volume: 0.10079537237888649,
  height: 0.8065476190476191}
- {id: 1, label: BODY_LEGS, length: 0.43768808574301554, volume: 0.7042660882140275,
  height: 0.3881330309901737}
- {id: 2, label: HEAD_UPARM, length: 0.30703527166482275, volume: 0.19493853940708605,
  height: 0.9603174603174603}
edges:
- [0, 1]
- [0, 2]
- [1, 2]

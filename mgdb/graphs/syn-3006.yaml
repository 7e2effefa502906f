id: syn-3006
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 1
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.04345047838875696, volume: 0.016439366015481016,
  height: 0.88256549232159}
- {id: 1, label: HEAD_UPARM, length: 0.22907243825959264, volume: 0.18908956874308883,
  height: 0.8985399037663846}
- {id: 2, label: LOWBODY, length: 0.02311591295603966, volume: 0.015333579063767047,
  height: 0.8211382113821137}
- {id: 3, label: LOWBODY, length: 0.08331299434041074, volume: 0.20486546258754149,
  height: 0.6775067750677507}
- {id: 4, label: ARM_A, length: 0.14533496446408586, volume: 0.11197935864356799,
  height: 0.9051490514905148}
- {id: 5, label: LEG_B, length: 0.23679025054302597, volume: 0.24179874677478805,
  height: 0.28117809479981587}
- {id: 6, label: LEG_A, length: 0.23892296104808813, volume: 0.22049391817176558,
  height: 0.2699665231946437}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]

id: syn-1841
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24822163833162045, volume: 0.09608404966571156,
  height: 0.8766233766233766}
- {id: 1, label: BODY_LEGS, length: 0.38851070812815736, volume: 0.6872970391595034,
  height: 0.37117720988688735}
- {id: 2, label: HEAD, length: 0.11085173827715053, volume: 0.123018147086915, height: 0.8953399541634834}
- {id: 3, label: ARM_A, length: 0.25241591526307167, volume: 0.0936007640878701, height: 0.8770053475935828}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]

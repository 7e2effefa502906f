id: syn-2215
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2026058323434612, volume: 0.09908617173929461, height: 0.6048582995951417}
- {id: 1, label: BODY_LEGS, length: 0.3968893251593608, volume: 0.6679253832792085,
  height: 0.291282894736842}
- {id: 2, label: HEAD, length: 0.11476353630594203, volume: 0.12325353070009817, height: 0.7256965944272447}
- {id: 3, label: ARM_A, length: 0.28574130619123583, volume: 0.10973491428139868,
  height: 0.8108108108108107}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]

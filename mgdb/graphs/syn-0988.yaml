id: syn-0988
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.204011952089695, volume: 0.09701360664428343, height: 0.8323063380281691}
- {id: 1, label: BODY, length: 0.11054295858694262, volume: 0.03816928786004594, height: 0.7353595255744995}
- {id: 2, label: BODY_LEGS, length: 0.3085408531192933, volume: 0.6233433468810743,
  height: 0.37374245472837014}
- {id: 3, label: HEAD, length: 0.165433763780973, volume: 0.14534370030040641, height: 0.9225352112676054}
- {id: 4, label: ARM_A, length: 0.21147047242309597, volume: 0.09613005831418978,
  height: 0.8331866197183099}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]

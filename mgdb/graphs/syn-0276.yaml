id: syn-0276
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together+walk_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23636610475586053, volume: 0.09703504043126686,
  height: 0.8207091055600321}
- {id: 1, label: BODY_LEGS, length: 0.42101605951671556, volume: 0.7165318957771789,
  height: 0.36544410075121514}
- {id: 2, label: HEAD, length: 0.10879387867482292, volume: 0.10152740341419587, height: 0.9031963470319636}
- {id: 3, label: ARM_A, length: 0.2338239570526011, volume: 0.0849056603773585, height: 0.6726027397260274}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]

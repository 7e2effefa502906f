id: syn-0548
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22991365116207013, volume: 0.11084753073107614,
  height: 0.6874682902080163}
- {id: 1, label: BODY_LEGS, length: 0.4197250570246705, volume: 0.6730644813456977,
  height: 0.37055955421407005}
- {id: 2, label: UNLABELED, length: 0.017416618096364942, volume: 0.00916540866939832,
  height: 0.7808219178082191}
- {id: 3, label: HEAD, length: 0.10962634151190877, volume: 0.12055208108690965, height: 0.8972602739726028}
- {id: 4, label: ARM_A, length: 0.22331833220498568, volume: 0.08637049816691827,
  height: 0.6971624266144814}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]

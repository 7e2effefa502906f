id: syn-1436
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18565329578640635, volume: 0.0946372239747634, height: 0.8535714285714285}
- {id: 1, label: LEG_B, length: 0.22002985442820797, volume: 0.21862570292140995,
  height: 0.2839147286821705}
- {id: 2, label: BODY, length: 0.08404401477099824, volume: 0.22438622959813467, height: 0.6744791666666666}
- {id: 3, label: HEAD, length: 0.07950858007268129, volume: 0.1178164860787272, height: 0.901851851851852}
- {id: 4, label: LEG_A, length: 0.24244582507666457, volume: 0.2529145521876286, height: 0.27372685185185186}
- {id: 5, label: ARM_A, length: 0.18831842986504158, volume: 0.09161980523933616,
  height: 0.8531746031746033}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

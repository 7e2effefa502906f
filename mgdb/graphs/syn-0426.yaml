id: syn-0426
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22578978197877791, volume: 0.21888790820829654,
  height: 0.2876712328767123}
- {id: 1, label: ARM_B, length: 0.1648087224270429, volume: 0.1056928508384819, height: 0.6969389480805005}
- {id: 2, label: LOWBODY, length: 0.0814291568569367, volume: 0.21469549867608118,
  height: 0.651255707762557}
- {id: 3, label: LEG_A, length: 0.2491129807505563, volume: 0.23532656663724622, height: 0.2552926525529265}
- {id: 4, label: BODY, length: 0.015235238662940074, volume: 0.0116946160635481, height: 0.7792998477929983}
- {id: 5, label: HEAD, length: 0.08817504425564944, volume: 0.11926301853486318, height: 0.8972602739726028}
- {id: 6, label: ARM_A, length: 0.17544907506809665, volume: 0.09443954104148278,
  height: 0.8224070450097849}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]

id: syn-0424
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17749172217827275, volume: 0.09983117613956108,
  height: 0.8100863243980009}
- {id: 1, label: HEAD, length: 0.06569338935353262, volume: 0.11817670230725943, height: 0.915492957746479}
- {id: 2, label: BODY, length: 0.020491959432359503, volume: 0.022172200337647725,
  height: 0.8122065727699531}
- {id: 3, label: LOWBODY, length: 0.08236420588148573, volume: 0.19538548114800228,
  height: 0.6907668231611895}
- {id: 4, label: LEG_B, length: 0.23729748830771882, volume: 0.24063027574563872,
  height: 0.27801592161665634}
- {id: 5, label: ARM_A, length: 0.16287399788463056, volume: 0.0842993809791784, height: 0.8115805946791862}
- {id: 6, label: LEG_A, length: 0.22717809423781732, volume: 0.23837929093978621,
  height: 0.29610219456272513}
- {id: 7, label: UNLABELED, length: 0.02660914272418274, volume: 0.0011254924029262805,
  height: 0.7690140845070422}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 7]

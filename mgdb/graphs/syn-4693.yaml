id: syn-4693
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:825
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 825
nodes:
- {id: 0, label: UNLABELED, length: 0.03112698080822183, volume: 0.0013732292570106967,
  height: 0.5421052631578946}
- {id: 1, label: ARM_A, length: 0.1434458387456656, volume: 0.10132986412257877, height: 0.6776315789473685}
- {id: 2, label: BODY_LEGS, length: 0.2431747527785622, volume: 0.4532379300375831,
  height: 0.519736842105263}
- {id: 3, label: UNLABELED, length: 0.01646775614622481, volume: 0.006215669268574733,
  height: 0.7880116959064326}
- {id: 4, label: ARM_B, length: 0.14321202886159393, volume: 0.09005492917028042,
  height: 0.7593700159489635}
- {id: 5, label: HEAD_UPARM, length: 0.09735730060203124, volume: 0.16948540040474125,
  height: 0.9013157894736841}
- {id: 6, label: BODY_LEGS, length: 0.26910829758989263, volume: 0.17505059265683723,
  height: 0.13500213949507914}
- {id: 7, label: UNLABELED, length: 0.034024665341016794, volume: 0.0023850823937554204,
  height: 0.7368421052631579}
- {id: 8, label: UNLABELED, length: 0.02208237912679091, volume: 0.0008673026886383347,
  height: 0.7664473684210525}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 7]
- [4, 8]
- [7, 8]

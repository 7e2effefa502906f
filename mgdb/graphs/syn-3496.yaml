id: syn-3496
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.09563727137596198, volume: 0.09219985621854782,
  height: 0.8352941176470586}
- {id: 1, label: UNLABELED, length: 0.028306277399452844, volume: 0.0031751737359213997,
  height: 0.9235294117647059}
- {id: 2, label: LOWARM_B, length: 0.08634992825399875, volume: 0.04193625688952792,
  height: 0.9752321981424149}
- {id: 3, label: LEG_B, length: 0.20995114805619466, volume: 0.24011502516175412,
  height: 0.3885088919288645}
- {id: 4, label: BODY, length: 0.06852520443464519, volume: 0.1667864845434939, height: 0.6477508650519032}
- {id: 5, label: HEAD, length: 0.07915068740016501, volume: 0.08321351545650611, height: 0.8640522875816994}
- {id: 6, label: LOWARM_A, length: 0.08634992825399875, volume: 0.03786244907740235,
  height: 0.9752321981424149}
- {id: 7, label: LEG_A, length: 0.22178600605016802, volume: 0.2408339324227175, height: 0.2602076124567474}
- {id: 8, label: ARM_A, length: 0.09563727137596201, volume: 0.09082195063503475,
  height: 0.835294117647059}
- {id: 9, label: UNLABELED, length: 0.028306277399452844, volume: 0.003055355859094177,
  height: 0.9235294117647059}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 8]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 8]
- [6, 9]
- [8, 9]

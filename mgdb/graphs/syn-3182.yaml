id: syn-3182
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1731467867263982, volume: 0.10106899902818271, height: 0.8098765432098765}
- {id: 1, label: LEG_B, length: 0.2532408678881193, volume: 0.2528967631008448, height: 0.27786351165980794}
- {id: 2, label: BODY, length: 0.09297555267964415, volume: 0.19765268744860587, height: 0.6723822588020119}
- {id: 3, label: UNLABELED, length: 0.015549311620946396, volume: 0.007101741795619348,
  height: 0.7901234567901235}
- {id: 4, label: HEAD, length: 0.07934288079431474, volume: 0.1220752037078568, height: 0.9012345679012346}
- {id: 5, label: LEG_A, length: 0.25637528597979903, volume: 0.22404126485759143,
  height: 0.2616108171663727}
- {id: 6, label: ARM_A, length: 0.12936931431077833, volume: 0.09516334006129927,
  height: 0.7145061728395062}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]

id: syn-3462
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22868919922536718, volume: 0.1125446726028227, height: 0.5827619047619047}
- {id: 1, label: BODY_LEGS, length: 0.3618459228660437, volume: 0.6451632442909928,
  height: 0.2866161616161616}
- {id: 2, label: HEAD, length: 0.10728406281349076, volume: 0.12490156884123813, height: 0.7298039215686275}
- {id: 3, label: BODY, length: 0.017932697247021293, volume: 0.014052940820158701,
  height: 0.6311111111111111}
- {id: 4, label: ARM_A, length: 0.20917235477106216, volume: 0.09976376521897147,
  height: 0.8048958333333334}
- {id: 5, label: UNLABELED, length: 0.02056451676929515, volume: 0.0011508873947543765,
  height: 0.96}
- {id: 6, label: UNLABELED, length: 0.027984762717600628, volume: 0.0019989096856260218,
  height: 0.9758333333333333}
- {id: 7, label: UNLABELED, length: 0.026526483590119124, volume: 0.00042401114543582285,
  height: 0.9941666666666666}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]

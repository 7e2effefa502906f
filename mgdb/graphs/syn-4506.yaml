id: syn-4506
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3795
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3795
nodes:
- {id: 0, label: LEG_B, length: 0.15648303703529087, volume: 0.11943920194122407,
  height: 0.1686046511627907}
- {id: 1, label: BODY_LEGS, length: 0.1672903647669056, volume: 0.42545160420598543,
  height: 0.5}
- {id: 2, label: LEG_A, length: 0.1552130759562096, volume: 0.11296845510919387, height: 0.1577519379844961}
- {id: 3, label: ARM_B, length: 0.05759725807519245, volume: 0.07459333153590365,
  height: 0.7267441860465115}
- {id: 4, label: HEAD, length: 0.12747362542652144, volume: 0.1240226476139121, height: 0.7829457364341083}
- {id: 5, label: UNLABELED, length: 0.012279109276136554, volume: 0.0074593331535903655,
  height: 0.686046511627907}
- {id: 6, label: ARM_A, length: 0.18994047706070086, volume: 0.10577873640693808,
  height: 0.8202959830866807}
- {id: 7, label: ARM_A, length: 0.13372305240304264, volume: 0.03028669003325245,
  height: 0.87015503875969}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]

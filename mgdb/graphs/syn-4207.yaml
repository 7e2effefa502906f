id: syn-4207
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_A, length: 0.18032153741236628, volume: 0.11191335740072204,
  height: 0.21484910836762694}
- {id: 1, label: HEAD, length: 0.07662393425663645, volume: 0.13357400722021662, height: 0.28683127572016465}
- {id: 2, label: BODY, length: 0.06809114411456275, volume: 0.1314346837812542, height: 0.4614197530864198}
- {id: 3, label: LOWBODY, length: 0.06926048949837935, volume: 0.04278646877924857,
  height: 0.3926875593542261}
- {id: 4, label: ARM_B, length: 0.061593437174176854, volume: 0.039443775905869775,
  height: 0.3734567901234568}
- {id: 5, label: ARM_A, length: 0.08285379926283937, volume: 0.03703703703703704,
  height: 0.27790637860082307}
- {id: 6, label: UNLABELED, length: 0.02577948750404444, volume: 0.009894370905201231,
  height: 0.09053497942386832}
- {id: 7, label: LEG_A, length: 0.2111322330736909, volume: 0.28827383340018725, height: 0.7654320987654321}
- {id: 8, label: LOWARM_A, length: 0.02795411493573267, volume: 0.010295494050006687,
  height: 0.13697824808935924}
- {id: 9, label: LEG_B, length: 0.04725074931782596, volume: 0.10576280251370505,
  height: 0.4753086419753087}
- {id: 10, label: LEG_A, length: 0.03794674046945816, volume: 0.01724829522663458,
  height: 0.04938271604938273}
- {id: 11, label: LEG_B, length: 0.1000779900207086, volume: 0.06712127289744618,
  height: 0.2788065843621399}
- {id: 12, label: UNLABELED, length: 0.011114342959578284, volume: 0.005214600882470919,
  height: 0.40740740740740755}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 7]
- [2, 9]
- [3, 4]
- [3, 5]
- [3, 9]
- [3, 12]
- [4, 5]
- [4, 11]
- [4, 12]
- [5, 8]
- [5, 11]
- [6, 8]
- [6, 10]
- [7, 9]
- [8, 10]
- [8, 11]
- [9, 12]
- [11, 12]

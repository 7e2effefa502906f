id: syn-4650
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 105
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2923783223598692, volume: 0.5116037665900498,
  height: 0.7789703836215465}
- {id: 1, label: LEG_B, length: 0.034353731564320006, volume: 0.012382294060947582,
  height: 0.009302325581395354}
- {id: 2, label: LEG_A, length: 0.20309871694131287, volume: 0.049751612664046874,
  height: 0.1002906976744186}
- {id: 3, label: LEG_A, length: 0.10999118520108178, volume: 0.03403277229925114,
  height: 0.11046511627906977}
- {id: 4, label: BODY_LEGS, length: 0.2412113237252661, volume: 0.3055534959590718,
  height: 0.3723430857714429}
- {id: 5, label: LOWARM_A, length: 0.11896672020815005, volume: 0.08667605842663306,
  height: 0.5503875968992249}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]

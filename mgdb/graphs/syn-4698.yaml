id: syn-4698
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 105
nodes:
- {id: 0, label: UNLABELED, length: 0.031158370711233126, volume: 0.0010088635872306695,
  height: 0.523943661971831}
- {id: 1, label: ARM_A, length: 0.1353863415875156, volume: 0.11688405274915327, height: 0.6330985915492958}
- {id: 2, label: LEG_B, length: 0.21917513140274003, volume: 0.10333645600634142,
  height: 0.20793180133432168}
- {id: 3, label: LEG_A, length: 0.06001867481523914, volume: 0.07732218779275059,
  height: 0.5281690140845071}
- {id: 4, label: LEG_B, length: 0.057118068121859364, volume: 0.01952871658139367,
  height: 0.408450704225352}
- {id: 5, label: HEAD_BODY_ARMS, length: 0.18606698714405484, volume: 0.43842329033652805,
  height: 0.8189134808853119}
- {id: 6, label: BODY, length: 0.021008052054802606, volume: 0.03314837500900771,
  height: 0.6126760563380281}
- {id: 7, label: LEG_A, length: 0.29006837416255526, volume: 0.2103480579375946, height: 0.2715013485166316}
edges:
- [0, 1]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [6, 7]

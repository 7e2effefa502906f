id: syn-3983
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4410
nodes:
- {id: 0, label: LEG_B, length: 0.2576860743792524, volume: 0.18174990612091624, height: 0.25717578043159434}
- {id: 1, label: LEG_A, length: 0.27538550631705666, volume: 0.20978845913130553,
  height: 0.24586214121097838}
- {id: 2, label: LOWARM_A, length: 0.12215710886460088, volume: 0.09087495306045812,
  height: 0.5468998410174881}
- {id: 3, label: LOWBODY, length: 0.019099459914075505, volume: 0.013768932281887596,
  height: 0.551051051051051}
- {id: 4, label: BODY, length: 0.07336083945671763, volume: 0.13919138815871823, height: 0.6486486486486487}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.12807333210333421, volume: 0.25985730379271493,
  height: 0.8648648648648649}
- {id: 6, label: ARM_A, length: 0.12423767896496277, volume: 0.10476905745399925,
  height: 0.6330014224751068}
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

id: syn-4008
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 510
nodes:
- {id: 0, label: LOWBODY, length: 0.11039472188962597, volume: 0.2710154673839946,
  height: 0.6481187069422362}
- {id: 1, label: LEG_B, length: 0.2423561505791254, volume: 0.19273705447209144, height: 0.2571962206108548}
- {id: 2, label: LEG_A, length: 0.22254871081775984, volume: 0.17713517148621385,
  height: 0.3588588588588589}
- {id: 3, label: BODY, length: 0.018178962369958605, volume: 0.014794889038332213,
  height: 0.7717717717717718}
- {id: 4, label: ARM_A, length: 0.20610102389035637, volume: 0.12158708809683927,
  height: 0.740990990990991}
- {id: 5, label: ARM_B, length: 0.09368377092398672, volume: 0.07505043712172159,
  height: 0.7579579579579581}
- {id: 6, label: HEAD_UPARM, length: 0.10673665952918712, volume: 0.147679892400807,
  height: 0.8980855855855856}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]

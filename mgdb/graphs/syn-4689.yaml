id: syn-4689
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_A, length: 0.14504658645214719, volume: 0.08318291215403129,
  height: 0.7057004830917876}
- {id: 1, label: LEG_A, length: 0.24128130695423072, volume: 0.17990373044524668,
  height: 0.2590476190476189}
- {id: 2, label: LOWBODY, length: 0.11730478935079174, volume: 0.27940734055354993,
  height: 0.6533333333333332}
- {id: 3, label: BODY, length: 0.031406740198134005, volume: 0.02865523465703971,
  height: 0.8142222222222223}
- {id: 4, label: HEAD_UPARM, length: 0.07612224855863303, volume: 0.1365824308062575,
  height: 0.9259259259259257}
- {id: 5, label: LEG_B, length: 0.2334111285557657, volume: 0.18231046931407943, height: 0.259047619047619}
- {id: 6, label: ARM_B, length: 0.15542719993029752, volume: 0.10995788206979543,
  height: 0.6938461538461538}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]

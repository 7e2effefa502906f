id: syn-4260
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.18107930989205737, volume: 0.10181913362125376,
  height: 0.6784037558685446}
- {id: 1, label: LOWBODY, length: 0.024198987437743208, volume: 0.05405051694804344,
  height: 0.6056338028169014}
- {id: 2, label: LEG_B, length: 0.25251933001438803, volume: 0.23190681847925662,
  height: 0.2756081946222791}
- {id: 3, label: BODY, length: 0.05592341451597166, volume: 0.09017144352833399, height: 0.6981220657276996}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.10636871474426414, volume: 0.19709462112288964,
  height: 0.8870477768572218}
- {id: 5, label: ARM_A, length: 0.10974230988847239, volume: 0.09514461457924354,
  height: 0.6400625978090768}
- {id: 6, label: LEG_A, length: 0.2701679335071033, volume: 0.22981285172097893, height: 0.2639314145744029}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]

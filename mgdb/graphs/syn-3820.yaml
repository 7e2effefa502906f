id: syn-3820
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2160
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2160
nodes:
- {id: 0, label: ARM_B, length: 0.11437203831799843, volume: 0.09168765743073048,
  height: 0.6286215978928884}
- {id: 1, label: LEG_B, length: 0.2848526636522471, volume: 0.24874055415617127, height: 0.2924016282225237}
- {id: 2, label: BODY, length: 0.04158829988167423, volume: 0.04080604534005038, height: 0.7164179104477612}
- {id: 3, label: LOWBODY, length: 0.027566270229736147, volume: 0.05188916876574308,
  height: 0.6417910447761194}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.1175234175687723, volume: 0.23148614609571788,
  height: 0.880597014925373}
- {id: 5, label: LEG_A, length: 0.2861810314537754, volume: 0.24458438287153655, height: 0.2855721393034825}
- {id: 6, label: ARM_A, length: 0.1279162788957965, volume: 0.09080604534005038, height: 0.6488609583660644}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]

id: syn-4184
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 180
nodes:
- {id: 0, label: ARM_B, length: 0.16954655039198413, volume: 0.07960396039603962,
  height: 0.8251915708812262}
- {id: 1, label: LEG_B, length: 0.19913924619827847, volume: 0.16343234323432346,
  height: 0.3189439439439438}
- {id: 2, label: HEAD, length: 0.07443126500988126, volume: 0.10310231023102312, height: 0.9166666666666666}
- {id: 3, label: BODY, length: 0.019918475497484166, volume: 0.024290429042904293,
  height: 0.8125}
- {id: 4, label: ARM_A, length: 0.19706520819983295, volume: 0.10231023102310231,
  height: 0.6994949494949495}
- {id: 5, label: LEG_A, length: 0.21101476244975925, volume: 0.16501650165016504,
  height: 0.21083583583583576}
- {id: 6, label: BODY_LEGS, length: 0.12888449225277995, volume: 0.3622442244224423,
  height: 0.6317515432098766}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]

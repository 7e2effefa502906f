id: syn-4394
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1710
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1710
nodes:
- {id: 0, label: LEG_B, length: 0.26308763179654016, volume: 0.25150355385456535,
  height: 0.24824297188755023}
- {id: 1, label: LEG_A, length: 0.2508427931634275, volume: 0.21500820120284309, height: 0.24780941949616644}
- {id: 2, label: LOWBODY, length: 0.08380132904474423, volume: 0.217741935483871,
  height: 0.6028821167021026}
- {id: 3, label: ARM_B, length: 0.16389517692709038, volume: 0.09786768726079827,
  height: 0.8461431934635091}
- {id: 4, label: BODY, length: 0.014808015290881006, volume: 0.017632586112629856,
  height: 0.7215528781793843}
- {id: 5, label: HEAD, length: 0.08218288222445165, volume: 0.11714051394204485, height: 0.825301204819277}
- {id: 6, label: ARM_A, length: 0.14138217155286478, volume: 0.08310552214324769,
  height: 0.7148594377510041}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]

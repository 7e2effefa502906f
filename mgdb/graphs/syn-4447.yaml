id: syn-4447
topology: ARM+BODY+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_A, length: 0.12932814107543925, volume: 0.0570779138780149, height: 0.5852401566687281}
- {id: 1, label: BODY, length: 0.053560863794576224, volume: 0.06856926379593382,
  height: 0.7003367003367003}
- {id: 2, label: LOWBODY, length: 0.038833420249370844, volume: 0.07197878520015152,
  height: 0.6031746031746031}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.12252828185857113, volume: 0.21543124131834823,
  height: 0.8766233766233765}
- {id: 4, label: LEG_B, length: 0.2629367277806433, volume: 0.22869049122363933, height: 0.26821789321789324}
- {id: 5, label: BODY_ARM, length: 0.12405942262802475, volume: 0.13511807046344235,
  height: 0.6538961038961039}
- {id: 6, label: LEG_A, length: 0.2687531426133746, volume: 0.22313423412046973, height: 0.26802183323922435}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]

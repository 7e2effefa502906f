id: syn-4236
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 180
nodes:
- {id: 0, label: LEG_B, length: 0.13640245283210833, volume: 0.20345140781108084,
  height: 0.6149999999999999}
- {id: 1, label: ARM_B, length: 0.1440569589072427, volume: 0.10198520825223824, height: 0.7831607495069032}
- {id: 2, label: HEAD, length: 0.07865927521612745, volume: 0.1187232386142468, height: 0.896681749622926}
- {id: 3, label: LEG_A, length: 0.24207003169982066, volume: 0.25626054236408463,
  height: 0.2719959778783308}
- {id: 4, label: BODY, length: 0.06343238267278495, volume: 0.15687037757882447, height: 0.6803418803418803}
- {id: 5, label: ARM_A, length: 0.18241634087905467, volume: 0.09588685610483977,
  height: 0.852920227920228}
- {id: 6, label: LOWARM_A, length: 0.026955362399076015, volume: 0.011937199948099131,
  height: 0.7163461538461536}
- {id: 7, label: LEG_A, length: 0.12600719539378505, volume: 0.05488516932658623,
  height: 0.6848776223776223}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [0, 7]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 7]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
- [6, 7]

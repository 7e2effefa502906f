id: syn-4068
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2490
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2490
nodes:
- {id: 0, label: LEG_A, length: 0.26365634480997613, volume: 0.21592091571279914,
  height: 0.26504914004914}
- {id: 1, label: BODY, length: 0.10421655400507163, volume: 0.21318938605619145, height: 0.6633545310015899}
- {id: 2, label: ARM_A, length: 0.12644134073171273, volume: 0.11186264308012486,
  height: 0.6881223328591749}
- {id: 3, label: LEG_B, length: 0.2595515936767146, volume: 0.23829344432882413, height: 0.280258519388954}
- {id: 4, label: HEAD, length: 0.08495812291116407, volume: 0.1307232049947971, height: 0.9040540540540541}
- {id: 5, label: ARM_B, length: 0.16117604386536097, volume: 0.09001040582726326,
  height: 0.684934934934935}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]

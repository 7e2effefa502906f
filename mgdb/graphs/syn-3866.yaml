id: syn-3866
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 840
nodes:
- {id: 0, label: LEG_B, length: 0.23478095576569785, volume: 0.22814070351758792,
  height: 0.34722838137472295}
- {id: 1, label: LEG_A, length: 0.2433648935504782, volume: 0.23643216080402008, height: 0.33801652892561984}
- {id: 2, label: BODY, length: 0.08926813509068583, volume: 0.20238693467336683, height: 0.7850649350649351}
- {id: 3, label: ARM_B, length: 0.15403859917451931, volume: 0.1056532663316583, height: 0.7374125874125875}
- {id: 4, label: ARM_A, length: 0.1914283576717016, volume: 0.0922110552763819, height: 0.7057575757575757}
- {id: 5, label: HEAD, length: 0.08711905874691726, volume: 0.13517587939698492, height: 0.9327272727272728}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]

id: syn-4445
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.16721706170704734, volume: 0.1109172482552343, height: 0.605092091007584}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.10434471322253576, volume: 0.20152043868394814,
  height: 0.8661971830985914}
- {id: 2, label: LEG_B, length: 0.2597166599658899, volume: 0.23143070787637088, height: 0.24788732394366197}
- {id: 3, label: LOWBODY, length: 0.044310988398602084, volume: 0.0778913260219342,
  height: 0.5779864371413668}
- {id: 4, label: BODY, length: 0.04142843987212198, volume: 0.05844965104685942, height: 0.6887994634473508}
- {id: 5, label: LEG_A, length: 0.2590197528554544, volume: 0.2286889332003988, height: 0.2552387495705943}
- {id: 6, label: ARM_A, length: 0.12396238397834845, volume: 0.09110169491525423,
  height: 0.5998211491169237}
edges:
- [0, 1]
- [0, 4]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]

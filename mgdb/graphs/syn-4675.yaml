id: syn-4675
topology: ARM*2+BODY+HEAD+LEG*2/c0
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
- {id: 0, label: ARM_A, length: 0.1407992738155205, volume: 0.08945393275637589, height: 0.6965258215962441}
- {id: 1, label: LEG_A, length: 0.2604570872719879, volume: 0.24791299685992188, height: 0.29389671361502356}
- {id: 2, label: BODY, length: 0.027711440610733662, volume: 0.02795435398636746,
  height: 0.7875586854460093}
- {id: 3, label: HEAD, length: 0.08751561490645844, volume: 0.16473922034157923, height: 0.9077800134138162}
- {id: 4, label: LEG_B, length: 0.2547172578590446, volume: 0.2269280845523474, height: 0.277097366809553}
- {id: 5, label: LOWBODY, length: 0.07993071422806129, volume: 0.1374741517959715,
  height: 0.6764174792343808}
- {id: 6, label: ARM_B, length: 0.1488686113081938, volume: 0.10553725970743663, height: 0.5987871674491392}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 5]
- [5, 6]

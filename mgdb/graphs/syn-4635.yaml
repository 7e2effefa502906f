id: syn-4635
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2265
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2265
nodes:
- {id: 0, label: ARM_B, length: 0.15290446363575208, volume: 0.08625296912114015,
  height: 0.8181818181818181}
- {id: 1, label: BODY, length: 0.01934106697006111, volume: 0.017443586698337295,
  height: 0.7077922077922076}
- {id: 2, label: HEAD, length: 0.0760821345471782, volume: 0.13093824228028506, height: 0.8311688311688311}
- {id: 3, label: LEG_B, length: 0.250738091212893, volume: 0.2503711401425178, height: 0.27331759149940965}
- {id: 4, label: LOWBODY, length: 0.08294951918816186, volume: 0.15728919239904987,
  height: 0.6038961038961038}
- {id: 5, label: ARM_A, length: 0.1617531448764591, volume: 0.10681413301662708, height: 0.8320644872369011}
- {id: 6, label: LEG_A, length: 0.2562315795694946, volume: 0.2508907363420428, height: 0.2710333145115754}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]

id: syn-4044
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1770
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1770
nodes:
- {id: 0, label: ARM_B, length: 0.1692152975711549, volume: 0.09590373161541266, height: 0.6752799310938844}
- {id: 1, label: LEG_B, length: 0.24482089574055427, volume: 0.24006320651513308,
  height: 0.11341422312099766}
- {id: 2, label: BODY, length: 0.07322719176945258, volume: 0.1770997933633159, height: 0.3726893261776983}
- {id: 3, label: HEAD, length: 0.08882687704268905, volume: 0.11365017624893643, height: 0.7311046511627907}
- {id: 4, label: LEG_A, length: 0.24124803266331157, volume: 0.27543454479154, height: 0.15082574991573983}
- {id: 5, label: ARM_A, length: 0.1826617052128376, volume: 0.09784854746566185, height: 0.7621905476369092}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

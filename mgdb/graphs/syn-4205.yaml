id: syn-4205
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 120
nodes:
- {id: 0, label: LEG_B, length: 0.16768031361156427, volume: 0.19515151515151516,
  height: 0.613113897596656}
- {id: 1, label: ARM_B, length: 0.14759626417263877, volume: 0.09764309764309766,
  height: 0.5681818181818182}
- {id: 2, label: LEG_A, length: 0.07738060022973339, volume: 0.03744107744107744,
  height: 0.14772727272727276}
- {id: 3, label: HEAD, length: 0.07592125013945032, volume: 0.11515151515151516, height: 0.8059440559440562}
- {id: 4, label: BODY, length: 0.08612109063915983, volume: 0.1894949494949495, height: 0.9035353535353535}
- {id: 5, label: ARM_A, length: 0.17507483388639683, volume: 0.087003367003367, height: 0.7150974025974026}
- {id: 6, label: LEG_A, length: 0.2702256473210565, volume: 0.27811447811447815, height: 0.6338383838383839}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]

id: syn-4569
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 555
nodes:
- {id: 0, label: ARM_A, length: 0.1903866097159952, volume: 0.11228757006851145, height: 0.8015046296296297}
- {id: 1, label: BODY, length: 0.07343304634984153, volume: 0.17643918498087022, height: 0.5753968253968254}
- {id: 2, label: HEAD, length: 0.08543741908975096, volume: 0.13355280718925172, height: 0.7765432098765435}
- {id: 3, label: ARM_B, length: 0.1859413128838391, volume: 0.09511522377435715, height: 0.828952608522501}
- {id: 4, label: LEG_A, length: 0.2185114206824192, volume: 0.2339176083281431, height: 0.25339506172839504}
- {id: 5, label: LEG_B, length: 0.24629019127815419, volume: 0.2486876056588665, height: 0.2357163364915303}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]

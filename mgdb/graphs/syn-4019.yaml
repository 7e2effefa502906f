id: syn-4019
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 840
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1973731414700345, volume: 0.1413533834586466,
  height: 0.11469780219780218}
- {id: 1, label: BODY_LEGS, length: 0.2980604290229901, volume: 0.5398496240601504,
  height: 0.5596689895470384}
- {id: 2, label: ARM_B, length: 0.19856389102413757, volume: 0.09624060150375938,
  height: 0.6996173469387756}
- {id: 3, label: BODY, length: 0.03429619893761718, volume: 0.028822055137844606,
  height: 0.8714285714285716}
- {id: 4, label: ARM_A, length: 0.1784183885756319, volume: 0.08270676691729321, height: 0.6854395604395604}
- {id: 5, label: HEAD, length: 0.09328795096958865, volume: 0.11102756892230575, height: 0.9368131868131869}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]

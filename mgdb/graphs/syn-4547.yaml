id: syn-4547
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 195
nodes:
- {id: 0, label: LEG_B, length: 0.22875170472972517, volume: 0.2517834662190516, height: 0.4729344729344729}
- {id: 1, label: BODY, length: 0.07296031784422012, volume: 0.16575744859420896, height: 0.6607142857142857}
- {id: 2, label: ARM_B, length: 0.17821327621112867, volume: 0.0994544691565254, height: 0.7595785440613027}
- {id: 3, label: HEAD, length: 0.09219145230685497, volume: 0.12203105329416701, height: 0.89429012345679}
- {id: 4, label: LEG_A, length: 0.24204863222029852, volume: 0.2502727654217373, height: 0.2850378787878787}
- {id: 5, label: ARM_A, length: 0.18583461668777257, volume: 0.1107007973143097, height: 0.8047138047138048}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]

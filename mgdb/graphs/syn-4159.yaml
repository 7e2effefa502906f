id: syn-4159
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_B, length: 0.18695956468198857, volume: 0.07889209766342872,
  height: 0.8209318996415772}
- {id: 1, label: LEG_B, length: 0.1787114788919065, volume: 0.14032554476240483, height: 0.21333333333333337}
- {id: 2, label: BODY, length: 0.01624196010653857, volume: 0.02677868206878446, height: 0.8014814814814816}
- {id: 3, label: LEG_A, length: 0.17301232803441852, volume: 0.11709110002625361,
  height: 0.18933333333333333}
- {id: 4, label: BODY_LEGS, length: 0.16312675391229367, volume: 0.43147807823575746,
  height: 0.5936507936507937}
- {id: 5, label: HEAD, length: 0.07502323942517072, volume: 0.10698346022578106, height: 0.913015873015873}
- {id: 6, label: ARM_A, length: 0.2069246749476835, volume: 0.09845103701758992, height: 0.7320987654320986}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 6]

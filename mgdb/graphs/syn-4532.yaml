id: syn-4532
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 735
nodes:
- {id: 0, label: ARM_A, length: 0.1790621218421623, volume: 0.09870989645221523, height: 0.9167717528373267}
- {id: 1, label: BODY, length: 0.09416159466168293, volume: 0.17866236632150737, height: 0.6994535519125684}
- {id: 2, label: HEAD, length: 0.06648243655587499, volume: 0.1124596842641317, height: 0.8754098360655734}
- {id: 3, label: ARM_B, length: 0.1914460472015617, volume: 0.09930402308606347, height: 0.7516145057128664}
- {id: 4, label: LEG_A, length: 0.23221988466806784, volume: 0.2560685791885927, height: 0.6463700234192037}
- {id: 5, label: LEG_B, length: 0.23662791507065026, volume: 0.2547954506874893, height: 0.2885245901639344}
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

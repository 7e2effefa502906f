id: syn-4489
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:735
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 735
nodes:
- {id: 0, label: BODY_LEGS, length: 0.3702488933734969, volume: 0.619874790582841,
  height: 0.4421818181818183}
- {id: 1, label: BODY, length: 0.021413933680881417, volume: 0.014989859800723041,
  height: 0.8545454545454547}
- {id: 2, label: ARM_A, length: 0.24740973780289569, volume: 0.11797901419627899,
  height: 0.7642857142857145}
- {id: 3, label: ARM_B, length: 0.23670277096245496, volume: 0.10916144960761837,
  height: 0.7414141414141413}
- {id: 4, label: HEAD, length: 0.12422466418027092, volume: 0.13799488581253858, height: 0.9352272727272729}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]

id: syn-4506
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 915
nodes:
- {id: 0, label: LEG_B, length: 0.19960357615918894, volume: 0.1837488457987073, height: 0.3664197530864197}
- {id: 1, label: BODY_LEGS, length: 0.10498986436312399, volume: 0.27977839335180055,
  height: 0.8120987654320986}
- {id: 2, label: LEG_A, length: 0.22879685607835876, volume: 0.16696046335935533,
  height: 0.31358024691358033}
- {id: 3, label: ARM_B, length: 0.16525199720611802, volume: 0.10559892554352389,
  height: 0.7684444444444444}
- {id: 4, label: ARM_A, length: 0.14683601521471845, volume: 0.11189456895828087,
  height: 0.7394444444444445}
- {id: 5, label: HEAD, length: 0.11133180164494562, volume: 0.15033996474439687, height: 0.945138888888889}
- {id: 6, label: UNLABELED, length: 0.04318988933354644, volume: 0.0016788382439351971,
  height: 0.5777777777777777}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]

id: syn-4010
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 570
nodes:
- {id: 0, label: BODY_LEGS, length: 0.15561340215727634, volume: 0.3954764453961457,
  height: 0.6164383561643835}
- {id: 1, label: LEG_A, length: 0.22214950018665344, volume: 0.14547644539614563,
  height: 0.20856472911267424}
- {id: 2, label: LEG_B, length: 0.1675475989240356, volume: 0.1427997858672377, height: 0.29442922374429226}
- {id: 3, label: ARM_B, length: 0.17659017130320107, volume: 0.10412205567451821,
  height: 0.745433789954338}
- {id: 4, label: BODY, length: 0.031917699735744244, volume: 0.033725910064239834,
  height: 0.8073059360730593}
- {id: 5, label: ARM_A, length: 0.16871715853963748, volume: 0.08070128479657389,
  height: 0.714436248682824}
- {id: 6, label: HEAD, length: 0.0774644691534519, volume: 0.09769807280513919, height: 0.9178082191780821}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]

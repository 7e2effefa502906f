id: syn-4279
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.12268277855470604, volume: 0.09580917237743806,
  height: 0.6396135265700483}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.09211869776472616, volume: 0.18621507643647864,
  height: 0.898550724637681}
- {id: 2, label: LEG_B, length: 0.25114798599748245, volume: 0.2219293621507644, height: 0.27053140096618356}
- {id: 3, label: ARM_A, length: 0.16716397940655817, volume: 0.10226673695308382,
  height: 0.7391304347826088}
- {id: 4, label: BODY, length: 0.031489263145252536, volume: 0.04177648919346336,
  height: 0.7671497584541064}
- {id: 5, label: LOWBODY, length: 0.06220922853842812, volume: 0.1265155508697944,
  height: 0.6594202898550725}
- {id: 6, label: LEG_A, length: 0.2731880665928464, volume: 0.22548761201897735, height: 0.2830687830687831}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 5]
- [5, 6]

id: syn-4665
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 465
nodes:
- {id: 0, label: LEG_B, length: 0.22197959933526148, volume: 0.22624601940309563,
  height: 0.29237023139462165}
- {id: 1, label: BODY, length: 0.07935712052318177, volume: 0.17633118566244538, height: 0.641025641025641}
- {id: 2, label: LEG_A, length: 0.23022447131506496, volume: 0.2634229430496927, height: 0.26923076923076916}
- {id: 3, label: ARM_B, length: 0.13210172289764058, volume: 0.08990594682663113,
  height: 0.7193084693084694}
- {id: 4, label: UNLABELED, length: 0.01167986430718029, volume: 0.002592016588906169,
  height: 0.7564102564102564}
- {id: 5, label: HEAD, length: 0.09274746135647931, volume: 0.13656224542694217, height: 0.8846153846153845}
- {id: 6, label: ARM_A, length: 0.1810689855107125, volume: 0.10145893505147005, height: 0.716006216006216}
- {id: 7, label: UNLABELED, length: 0.02184417390004734, volume: 0.0009627490187365771,
  height: 0.7222222222222222}
- {id: 8, label: UNLABELED, length: 0.028996600854431717, volume: 0.002517958972080279,
  height: 0.7085470085470085}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 7]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [7, 8]

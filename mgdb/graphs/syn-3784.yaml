id: syn-3784
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1020
nodes:
- {id: 0, label: LEG_B, length: 0.23428377137935516, volume: 0.14215064671569871,
  height: 0.19559500328731091}
- {id: 1, label: ARM_B, length: 0.09336382081029435, volume: 0.07836672584326655,
  height: 0.652014652014652}
- {id: 2, label: BODY_LEGS, length: 0.1301733563369371, volume: 0.2756784174486432,
  height: 0.5641025641025642}
- {id: 3, label: LEG_A, length: 0.24832388459815752, volume: 0.14671569870656861,
  height: 0.1959237343852728}
- {id: 4, label: BODY, length: 0.06072391420859509, volume: 0.09878265280243471, height: 0.7499999999999999}
- {id: 5, label: HEAD_UPARM, length: 0.10638647395517427, volume: 0.1912249556175501,
  height: 0.9038461538461537}
- {id: 6, label: ARM_A, length: 0.12674477871148657, volume: 0.06708090286583819,
  height: 0.7037786774628879}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]

id: syn-4576
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1815
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1815
nodes:
- {id: 0, label: BODY_LEGS, length: 0.09062889013443981, volume: 0.23724668064290708,
  height: 0.6357142857142857}
- {id: 1, label: LEG_B, length: 0.24457461224470234, volume: 0.19863731656184488,
  height: 0.25142857142857145}
- {id: 2, label: LEG_A, length: 0.2566229938598749, volume: 0.20632424877707897, height: 0.24564459930313592}
- {id: 3, label: ARM_B, length: 0.1616281097423226, volume: 0.10097833682739343, height: 0.8634920634920635}
- {id: 4, label: HEAD_UPARM, length: 0.09415016405804318, volume: 0.18142907058001398,
  height: 0.8925595238095239}
- {id: 5, label: UNLABELED, length: 0.01655723668146702, volume: 0.004891684136967156,
  height: 0.7603174603174604}
- {id: 6, label: ARM_A, length: 0.09731646999450648, volume: 0.06673654786862335,
  height: 0.7785714285714285}
- {id: 7, label: UNLABELED, length: 0.016694014428000493, volume: 0.002445842068483578,
  height: 0.9464285714285716}
- {id: 8, label: UNLABELED, length: 0.021827508856643123, volume: 0.001310272536687631,
  height: 0.9785714285714288}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 7]
- [3, 8]
- [4, 5]
- [5, 6]
- [7, 8]

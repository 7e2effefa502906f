id: syn-4136
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 300
nodes:
- {id: 0, label: LEG_A, length: 0.11195144544462465, volume: 0.054249326475630674,
  height: 0.1328725038402457}
- {id: 1, label: LEG_B, length: 0.09356931812229584, volume: 0.13935831496448692,
  height: 0.4112903225806452}
- {id: 2, label: LEG_A, length: 0.06984679277927328, volume: 0.02951261327455303,
  height: 0.2834101382488479}
- {id: 3, label: ARM_A, length: 0.17648586061110516, volume: 0.10188586823414159,
  height: 0.7111436950146628}
- {id: 4, label: BODY, length: 0.1078305407000064, volume: 0.2796963017389175, height: 0.6854838709677419}
- {id: 5, label: UNLABELED, length: 0.012965455769917327, volume: 0.008449669360764146,
  height: 0.8548387096774194}
- {id: 6, label: HEAD, length: 0.053363173800800155, volume: 0.09955914768552537,
  height: 0.9419354838709675}
- {id: 7, label: LEG_B, length: 0.09427635359797705, volume: 0.14462405094293415,
  height: 0.411764705882353}
- {id: 8, label: ARM_B, length: 0.17246924980610567, volume: 0.09270144501591968,
  height: 0.6921252371916508}
- {id: 9, label: LEG_A, length: 0.10724180936789439, volume: 0.049963262307127124,
  height: 0.14601018675721558}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 7]
- [2, 7]
- [2, 9]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
- [7, 9]

id: syn-4435
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2940
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2940
nodes:
- {id: 0, label: UNLABELED, length: 0.023325862899737565, volume: 0.0009045096265667399,
  height: 0.8233333333333334}
- {id: 1, label: UNLABELED, length: 0.021345283864650157, volume: 0.0011629409484429515,
  height: 0.8333333333333334}
- {id: 2, label: ARM_A, length: 0.07631234652946757, volume: 0.07378214239565836,
  height: 0.7721212121212121}
- {id: 3, label: ARM_B, length: 0.13929227840435254, volume: 0.10802429254425637,
  height: 0.7117460317460318}
- {id: 4, label: LEG_B, length: 0.2730623573599129, volume: 0.24189171727613387, height: 0.2682469135802468}
- {id: 5, label: BODY, length: 0.07489853863399774, volume: 0.1631993797648275, height: 0.6603174603174605}
- {id: 6, label: HEAD_UPARM, length: 0.11625389326845655, volume: 0.1792221217211526,
  height: 0.8859259259259259}
- {id: 7, label: LEG_A, length: 0.2755094390394248, volume: 0.23181289572296163, height: 0.26854320987654307}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]

id: syn-4101
topology: ARM*2+ARM_C+BODY_LEGS+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_C, length: 0.10193024811822976, volume: 0.02675943270002676,
  height: 0.6017943409247758}
- {id: 1, label: ARM_B, length: 0.0830935226269378, volume: 0.07653197752207654, height: 0.7435221783047871}
- {id: 2, label: LEG_A, length: 0.1001927566120985, volume: 0.0879047364195879, height: 0.2999746766401745}
- {id: 3, label: LEG_B, length: 0.1113225589091202, volume: 0.03853358308803853, height: 0.08735909822866345}
- {id: 4, label: UNLABELED, length: 0.039620323929510405, volume: 0.0065560610115065554,
  height: 0.2113526570048309}
- {id: 5, label: ARM_A, length: 0.08041380476225957, volume: 0.06502542146106503,
  height: 0.7657004830917875}
- {id: 6, label: HEAD, length: 0.08415703771049887, volume: 0.11279100883061279, height: 0.9119286510590859}
- {id: 7, label: UNLABELED, length: 0.035169979738326126, volume: 0.00668985817500669,
  height: 0.236231884057971}
- {id: 8, label: BODY_LEGS, length: 0.1871281262357845, volume: 0.46307198287396306,
  height: 0.6422128012240216}
- {id: 9, label: LEG_A, length: 0.09104544681556383, volume: 0.04468825260904469,
  height: 0.15830546265328876}
- {id: 10, label: UNLABELED, length: 0.01726217714390717, volume: 0.006422263848006422,
  height: 0.24637681159420297}
- {id: 11, label: LEG_B, length: 0.06866401739776308, volume: 0.06502542146106503,
  height: 0.3186214352501169}
edges:
- [0, 1]
- [0, 5]
- [1, 5]
- [1, 6]
- [1, 8]
- [2, 3]
- [2, 4]
- [2, 7]
- [2, 8]
- [2, 11]
- [3, 4]
- [3, 7]
- [4, 7]
- [4, 9]
- [4, 10]
- [5, 6]
- [5, 8]
- [6, 8]
- [7, 10]
- [7, 11]
- [8, 11]
- [9, 10]
- [10, 11]

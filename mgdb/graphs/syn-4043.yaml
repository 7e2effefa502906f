id: syn-4043
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1740
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1740
nodes:
- {id: 0, label: ARM_B, length: 0.14085253485627208, volume: 0.08832089080096166,
  height: 0.7148148148148148}
- {id: 1, label: BODY, length: 0.07203099637617479, volume: 0.16348222194103504, height: 0.42928571428571444}
- {id: 2, label: UNLABELED, length: 0.01100792699664287, volume: 0.005567506010375806,
  height: 0.5800000000000001}
- {id: 3, label: HEAD, length: 0.07801588844493136, volume: 0.11059091484246487, height: 0.76}
- {id: 4, label: LOWBODY, length: 0.08539594061881561, volume: 0.07832468682778691,
  height: 0.346875}
- {id: 5, label: LEG_A, length: 0.22557428855095316, volume: 0.26635454890547894,
  height: 0.155}
- {id: 6, label: ARM_A, length: 0.1733070710201826, volume: 0.08958623307604706, height: 0.7794117647058822}
- {id: 7, label: LEG_A, length: 0.05796450345350843, volume: 0.1075540933822599, height: 0.2627272727272727}
- {id: 8, label: LEG_B, length: 0.15585084968251922, volume: 0.09021890421358976,
  height: 0.148125}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 6]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 7]
- [7, 8]

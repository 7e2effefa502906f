id: syn-4055
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1920
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1920
nodes:
- {id: 0, label: ARM_B, length: 0.21808566417987227, volume: 0.10974042662554614,
  height: 0.8155844155844156}
- {id: 1, label: HEAD, length: 0.09194836076320256, volume: 0.12464662040606529, height: 0.7857142857142857}
- {id: 2, label: BODY, length: 0.11080447791963666, volume: 0.2775636083269083, height: 0.5717086834733894}
- {id: 3, label: LEG_B, length: 0.19904402765576326, volume: 0.18517090722179388,
  height: 0.2651888341543514}
- {id: 4, label: ARM_A, length: 0.15022937750887913, volume: 0.11153945001285018,
  height: 0.7896103896103897}
- {id: 5, label: LEG_A, length: 0.22988809197264606, volume: 0.1913389874068363, height: 0.23981481481481481}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]

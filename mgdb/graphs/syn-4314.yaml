id: syn-4314
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 180
nodes:
- {id: 0, label: BODY, length: 0.13067251162143637, volume: 0.31263185654008435, height: 0.6330532212885154}
- {id: 1, label: LEG_A, length: 0.24496694315655562, volume: 0.1776107594936709, height: 0.2338593974175036}
- {id: 2, label: LEG_B, length: 0.19727779882867358, volume: 0.1894778481012658, height: 0.2673010380622838}
- {id: 3, label: ARM_A, length: 0.15908928095946076, volume: 0.09638713080168775,
  height: 0.6841176470588236}
- {id: 4, label: HEAD, length: 0.09111326002104102, volume: 0.1227584388185654, height: 0.9033613445378151}
- {id: 5, label: ARM_B, length: 0.17688020541283284, volume: 0.10113396624472572,
  height: 0.7380174291938999}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]

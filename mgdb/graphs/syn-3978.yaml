id: syn-3978
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4110
nodes:
- {id: 0, label: LEG_B, length: 0.1962917596443878, volume: 0.14861797302710641, height: 0.19186046511627905}
- {id: 1, label: BODY_LEGS, length: 0.1619649985815206, volume: 0.3992522366137001,
  height: 0.5411129568106312}
- {id: 2, label: LEG_A, length: 0.183245376243921, volume: 0.14367739351048203, height: 0.20348837209302326}
- {id: 3, label: ARM_B, length: 0.20350865359240283, volume: 0.1046868740819869, height: 0.834625322997416}
- {id: 4, label: HEAD, length: 0.09134372802949545, volume: 0.1152356789958606, height: 0.8132694938440492}
- {id: 5, label: ARM_A, length: 0.16364548390827213, volume: 0.08852984377086393,
  height: 0.7959101844426623}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]

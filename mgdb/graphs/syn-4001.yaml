id: syn-4001
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 480
nodes:
- {id: 0, label: LEG_B, length: 0.2505981587064543, volume: 0.23160835439670077, height: 0.2564009222181774}
- {id: 1, label: LEG_A, length: 0.21107265525376437, volume: 0.2544898230677131, height: 0.3429626063232226}
- {id: 2, label: BODY, length: 0.06987940551484625, volume: 0.15405081814553676, height: 0.6355721393034824}
- {id: 3, label: ARM_B, length: 0.14067296278828909, volume: 0.08048423573234001,
  height: 0.7414016872160932}
- {id: 4, label: ARM_A, length: 0.20698844800829458, volume: 0.11001729413329783,
  height: 0.7124533582089552}
- {id: 5, label: HEAD_UPARM, length: 0.12078836972835136, volume: 0.1693494745244113,
  height: 0.8718905472636814}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]

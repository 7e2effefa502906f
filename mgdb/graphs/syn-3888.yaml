id: syn-3888
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1410
nodes:
- {id: 0, label: LEG_B, length: 0.22905121472519593, volume: 0.1713645943097998, height: 0.2576312576312576}
- {id: 1, label: BODY_LEGS, length: 0.1132609134872747, volume: 0.30334562697576395,
  height: 0.7145299145299144}
- {id: 2, label: LEG_A, length: 0.21037386336035255, volume: 0.1674130663856691, height: 0.3502719502719502}
- {id: 3, label: BODY, length: 0.04022737200688067, volume: 0.058614330874604846,
  height: 0.8837606837606837}
- {id: 4, label: ARM_A, length: 0.1806650487896241, volume: 0.12012644889357217, height: 0.8141025641025641}
- {id: 5, label: ARM_B, length: 0.16891371182638196, volume: 0.07099578503688092,
  height: 0.8430769230769232}
- {id: 6, label: HEAD, length: 0.05750787580429002, volume: 0.10814014752370917, height: 0.9646153846153845}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]

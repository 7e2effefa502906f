id: syn-4333
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 750
nodes:
- {id: 0, label: BODY_LEGS, length: 0.32589984953705736, volume: 0.13346814964610715,
  height: 0.12155844155844155}
- {id: 1, label: ARM_B, length: 0.16890375833357762, volume: 0.1012386248736097, height: 0.7385114885114885}
- {id: 2, label: ARM_A, length: 0.1298934840376813, volume: 0.08291203235591506, height: 0.7029220779220781}
- {id: 3, label: BODY_LEGS, length: 0.271485034280132, volume: 0.5293225480283114,
  height: 0.5326259106746912}
- {id: 4, label: HEAD_UPARM, length: 0.10381787381155176, volume: 0.1530586450960566,
  height: 0.9021915584415583}
edges:
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]

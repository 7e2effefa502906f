id: syn-3824
topology: ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2220
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2220
nodes:
- {id: 0, label: LEG_B, length: 0.24719779429423464, volume: 0.09741725175526579,
  height: 0.19375}
- {id: 1, label: BODY_LEGS, length: 0.22605877758902648, volume: 0.48019057171514534,
  height: 0.5875000000000001}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.13085356702570564, volume: 0.23620862587763286,
  height: 0.89375}
- {id: 3, label: LEG_A, length: 0.2178649071082031, volume: 0.10832497492477432, height: 0.21250000000000002}
- {id: 4, label: ARM_A, length: 0.17802495398283028, volume: 0.07785857572718154,
  height: 0.6826923076923078}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

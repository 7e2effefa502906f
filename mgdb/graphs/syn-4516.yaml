id: syn-4516
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1095
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.30652855221417985, volume: 0.25798847564169725,
  height: 0.8368243243243242}
- {id: 1, label: BODY_LEGS, length: 0.46187347108855975, volume: 0.6337524009079798,
  height: 0.32125}
- {id: 2, label: ARM_A, length: 0.23159797669726034, volume: 0.10825912345032303,
  height: 0.6334821428571427}
edges:
- [0, 1]
- [0, 2]
- [1, 2]

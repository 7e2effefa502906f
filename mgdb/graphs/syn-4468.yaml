id: syn-4468
topology: HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1455
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1455
nodes:
- {id: 0, label: LEG_A, length: 0.3255820618906458, volume: 0.20070031599624222, height: 0.24916163648558007}
- {id: 1, label: LOWARM_A, length: 0.10306090992650038, volume: 0.10564523016483048,
  height: 0.5723431498079387}
- {id: 2, label: LEG_B, length: 0.31151794153821116, volume: 0.2285421470663592, height: 0.2753521126760563}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2598390866446425, volume: 0.4651123067725681,
  height: 0.78125}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]

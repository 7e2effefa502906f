id: syn-4501
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 15
nodes:
- {id: 0, label: LEG_A, length: 0.3780973993843335, volume: 0.269622420474002, height: 0.25324675324675316}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.28983734116409854, volume: 0.4938271604938272,
  height: 0.7783549783549785}
- {id: 2, label: LEG_B, length: 0.332065259451568, volume: 0.2365504190321709, height: 0.2860805860805861}
edges:
- [0, 1]
- [0, 2]
- [1, 2]

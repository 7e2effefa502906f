id: syn-4251
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 630
nodes:
- {id: 0, label: ARM_B, length: 0.19579307055317927, volume: 0.09488286873445885,
  height: 0.6113532586135326}
- {id: 1, label: HEAD, length: 0.08182797368344488, volume: 0.1145138070933124, height: 0.8961900684931505}
- {id: 2, label: BODY, length: 0.10807444347451084, volume: 0.24198403350346814, height: 0.6512557077625569}
- {id: 3, label: ARM_A, length: 0.15546382119785018, volume: 0.09697683549273656,
  height: 0.7087614155251143}
- {id: 4, label: LEG_B, length: 0.23337000661208895, volume: 0.23923570213322862,
  height: 0.2671232876712329}
- {id: 5, label: LEG_A, length: 0.22547068447892601, volume: 0.21240675304279547,
  height: 0.2924842650870047}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]

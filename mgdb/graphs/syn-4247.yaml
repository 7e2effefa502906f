id: syn-4247
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.166080888834711, volume: 0.09752240379546652, height: 0.6901260504201681}
- {id: 1, label: LEG_B, length: 0.245624056976975, volume: 0.23207696362677913, height: 0.24614845938375343}
- {id: 2, label: LOWBODY, length: 0.09531665503313087, volume: 0.21599894570374276,
  height: 0.6691176470588236}
- {id: 3, label: BODY, length: 0.020623914415280678, volume: 0.017659462308908806,
  height: 0.8161764705882353}
- {id: 4, label: LEG_A, length: 0.2519585826824073, volume: 0.2312862414338429, height: 0.2691176470588236}
- {id: 5, label: HEAD, length: 0.06141078289177015, volume: 0.11083289404322616, height: 0.9191176470588236}
- {id: 6, label: ARM_A, length: 0.15898511916572486, volume: 0.09462308908803374,
  height: 0.701764705882353}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
